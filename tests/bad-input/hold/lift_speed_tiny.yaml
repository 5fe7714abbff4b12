# A lift at 1 nm/s would run without end.
object: 016_pear
object_position: [0.6, 0.0]
effector: gripper
grasp:
  position: [0.6, 0.0, 0.782]
  approach: [0, 0, -1]
  axis: [0, 1, 0]
motion: {lift_speed: 1.0e-9}
