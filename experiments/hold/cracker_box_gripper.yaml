# Scripted hold: the free-floating gripper closes on the 003_cracker_box from above, lifts it 0.2 m and holds it
# for 10 s. Run: build/orangesim hold experiments/hold/cracker_box_gripper.yaml
name: cracker_box_gripper
object: 003_cracker_box
object_position: [0.6, 0.0]   # m on the table (world x, y)
effector: gripper
grasp:
  position: [0.6, 0.0, 0.87]   # TCP, world (m); the table top is at 0.72
  approach: [0, 0, -1]        # straight down
  axis: [1, 0, 0]          # the fingers close along this direction
