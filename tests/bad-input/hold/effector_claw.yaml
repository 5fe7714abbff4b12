# No such end effector.
object: 016_pear
object_position: [0.6, 0.0]
effector: claw
