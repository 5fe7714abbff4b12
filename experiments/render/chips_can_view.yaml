# The robot at the table looking at the 001_chips_can, arms hanging, head tilted down: what the head
# camera sees before a grasp. Run: build/orangesim render experiments/render/chips_can_view.yaml --out results/render/chips_can
name: chips_can_view
object: 001_chips_can
effector: robot_view
object_position: [0.7, 0.0]   # m on the table (world x, y); the robot stands at the origin facing +x
object_yaw: 0             # rad about the vertical
