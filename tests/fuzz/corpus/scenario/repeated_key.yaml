# A repeated key: yaml-cpp would keep the first value.
object: 016_pear
object_position: [0.6, 0.0]
effector: gripper
grasp:
  position: [0.6, 0.0, 0.782]
  approach: [0, 0, -1]
  axis: [0, 1, 0]
object_friction: 0.5
object_friction: 3
