# Scripted hold: the free-floating gripper closes on the 061_foam_brick from above, lifts it 0.2 m and holds it
# for 10 s. Run: build/orangesim hold experiments/hold/foam_brick_gripper.yaml
name: foam_brick_gripper
object: 061_foam_brick
object_position: [0.6, 0.0]   # m on the table (world x, y)
effector: gripper
grasp:
  position: [0.6, 0.0, 0.782]   # TCP, world (m); the table top is at 0.72
  approach: [0, 0, -1]        # straight down
  axis: [1, 0, 0]          # the fingers close along this direction
