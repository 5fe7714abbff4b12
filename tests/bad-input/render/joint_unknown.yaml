# The robot has no such joint.
name: joint_unknown
object: 001_chips_can
effector: robot_view
object_position: [0.7, 0.0]
joints:
  no_such_joint: 1
