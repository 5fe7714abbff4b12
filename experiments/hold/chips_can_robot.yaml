# Scripted hold by the whole robot: the left arm at its zero pose reaches straight ahead, the torso
# puts the gripper's grasp frame 12 cm above the table top, the 001_chips_can stands between the
# open fingers, the gripper closes, the torso lifts it 0.2 m and the judge watches 10 s. Every
# joint is servoed meanwhile. Run: build/orangesim hold experiments/hold/chips_can_robot.yaml
name: chips_can_robot
object: 001_chips_can
effector: robot_gripper
grasp_height: 0.12   # m, grasp frame above the table top
motion: {lift: 0.2, lift_speed: 0.05, close_time: 1.5}
