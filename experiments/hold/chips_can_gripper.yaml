# Scripted hold: the free-floating gripper closes on the 001_chips_can from above, lifts it 0.2 m and holds it
# for 10 s. Run: build/orangesim hold experiments/hold/chips_can_gripper.yaml
name: chips_can_gripper
object: 001_chips_can
object_position: [0.6, 0.0]   # m on the table (world x, y)
effector: gripper
grasp:
  position: [0.6, 0.0, 0.91]   # TCP, world (m); the table top is at 0.72
  approach: [0, 0, -1]        # straight down
  axis: [0, 1, 0]          # the fingers close along this direction
motion:
  opening: 0.045              # m per finger: fully open, 7.5 mm clear of the 75 mm can on each side
