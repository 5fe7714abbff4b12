# Scripted hold: the free-floating gripper closes on the 016_pear from above, lifts it 0.2 m and holds it
# for 10 s. Run: build/orangesim hold experiments/hold/pear_gripper.yaml
name: pear_gripper
object: 016_pear
object_position: [0.6, 0.0]   # m on the table (world x, y)
effector: gripper
grasp:
  position: [0.6, 0.0, 0.782]   # TCP, world (m); the table top is at 0.72
  approach: [0, 0, -1]        # straight down
  axis: [0, 1, 0]          # the fingers close along this direction
