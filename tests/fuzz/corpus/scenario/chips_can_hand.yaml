# Scripted hold: the free-floating underactuated hand wraps from the side the 001_chips_can, lifts it 0.2 m and holds
# it for 10 s. Run: build/orangesim hold experiments/hold/chips_can_hand.yaml
name: chips_can_hand
object: 001_chips_can
object_position: [0.6, 0.0]   # m on the table (world x, y)
effector: hand
grasp:
  position: [0.575, -0.005, 0.845]   # the hand's grasp frame (TCP), world (m); table top at 0.72
  approach: [1, 0, 0]        # out of the palm, towards the object
  axis: [0, -1, 0]           # along the fingers
