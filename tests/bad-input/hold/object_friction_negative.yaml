# A negative friction would fall back to the URDF's value.
object: 016_pear
object_position: [0.6, 0.0]
effector: gripper
grasp:
  position: [0.6, 0.0, 0.782]
  approach: [0, 0, -1]
  axis: [0, 1, 0]
object_friction: -7
