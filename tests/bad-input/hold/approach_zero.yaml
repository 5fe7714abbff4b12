# A zero approach direction (blamed on grasp.approach, not grasp.axis).
object: 016_pear
object_position: [0.6, 0.0]
effector: gripper
grasp:
  position: [0.6, 0.0, 0.782]
  approach: [0, 0, 0]
  axis: [0, 1, 0]
