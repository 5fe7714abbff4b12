# The robot at the table looking at the 016_pear, arms hanging, head tilted down: what the head
# camera sees before a grasp. Run: build/orangesim render experiments/render/pear_view.yaml --out results/render/pear
name: pear_view
object: 016_pear
effector: robot_view
object_position: [0.7, 0.0]   # m on the table (world x, y); the robot stands at the origin facing +x
object_yaw: 0             # rad about the vertical
