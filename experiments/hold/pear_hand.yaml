# Scripted hold: the free-floating underactuated hand wraps from the side the 016_pear, lifts it 0.2 m and holds
# it for 10 s. Run: build/orangesim hold experiments/hold/pear_hand.yaml
name: pear_hand
object: 016_pear
object_position: [0.6, 0.0]   # m on the table (world x, y)
effector: hand
grasp:
  position: [0.565, -0.015, 0.778]   # the hand's grasp frame (TCP), world (m); table top at 0.72
  approach: [1, 0, 0]        # out of the palm, towards the object
  axis: [0, -1, 0]           # along the fingers
