# Scripted hold: the free-floating underactuated hand grasps from above the 061_foam_brick, lifts it 0.2 m and holds
# it for 10 s. Run: build/orangesim hold experiments/hold/foam_brick_hand.yaml
name: foam_brick_hand
object: 061_foam_brick
object_position: [0.6, 0.0]   # m on the table (world x, y)
effector: hand
grasp:
  position: [0.61, 0.0, 0.7675]   # the hand's grasp frame (TCP), world (m); table top at 0.72
  approach: [0, 0, -1]        # out of the palm, towards the object
  axis: [1, 0, 0]           # along the fingers
