# Scripted hold: the free-floating underactuated hand grasps from above the 003_cracker_box, lifts it 0.2 m and holds
# it for 10 s. Run: build/orangesim hold experiments/hold/cracker_box_hand.yaml
name: cracker_box_hand
object: 003_cracker_box
object_position: [0.6, 0.0]   # m on the table (world x, y)
effector: hand
grasp:
  position: [0.62, 0.0, 0.945]   # the hand's grasp frame (TCP), world (m); table top at 0.72
  approach: [0, 0, -1]        # out of the palm, towards the object
  axis: [1, 0, 0]           # along the fingers
