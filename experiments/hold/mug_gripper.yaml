# Scripted hold: the free-floating gripper closes on the 025_mug from above, lifts it 0.2 m and holds it
# for 10 s. Run: build/orangesim hold experiments/hold/mug_gripper.yaml
name: mug_gripper
object: 025_mug
object_position: [0.6, 0.0]   # m on the table (world x, y)
effector: gripper
grasp:
  position: [0.6, 0.0, 0.782]   # TCP, world (m); the table top is at 0.72
  approach: [0, 0, -1]        # straight down
  axis: [0, 1, 0]          # the fingers close along this direction
motion:
  opening: 0.045              # m per finger: fully open, 5 mm clear of the 80 mm mug on each side
