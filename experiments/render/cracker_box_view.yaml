# The robot at the table looking at the 003_cracker_box, arms hanging, head tilted down: what the head
# camera sees before a grasp. Run: build/orangesim render experiments/render/cracker_box_view.yaml --out results/render/cracker_box
name: cracker_box_view
object: 003_cracker_box
effector: robot_view
object_position: [0.7, 0.0]   # m on the table (world x, y); the robot stands at the origin facing +x
object_yaw: 0.5             # rad about the vertical
