# Scripted hold: the free-floating underactuated hand wraps from the side the 025_mug, lifts it 0.2 m and holds
# it for 10 s. Run: build/orangesim hold experiments/hold/mug_hand.yaml
name: mug_hand
object: 025_mug
object_position: [0.6, 0.0]   # m on the table (world x, y)
effector: hand
grasp:
  position: [0.575, -0.035, 0.7725]   # the hand's grasp frame (TCP), world (m); table top at 0.72
  approach: [1, 0, 0]        # out of the palm, towards the object
  axis: [0, -1, 0]           # along the fingers
