# The robot at the table looking at the 061_foam_brick, arms hanging, head tilted down: what the head
# camera sees before a grasp. Run: build/orangesim render experiments/render/foam_brick_view.yaml --out results/render/foam_brick
name: foam_brick_view
object: 061_foam_brick
effector: robot_view
object_position: [0.7, 0.0]   # m on the table (world x, y); the robot stands at the origin facing +x
object_yaw: 0.4             # rad about the vertical
