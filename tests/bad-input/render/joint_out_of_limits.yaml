# The torso lifts 0.35 m at most.
name: joint_out_of_limits
object: 001_chips_can
effector: robot_view
object_position: [0.7, 0.0]
joints:
  torso_lift_joint: 9
