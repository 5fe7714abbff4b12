# The robot at the table looking at the 025_mug, arms hanging, head tilted down: what the head
# camera sees before a grasp. Run: build/orangesim render experiments/render/mug_view.yaml --out results/render/mug
name: mug_view
object: 025_mug
effector: robot_view
object_position: [0.7, 0.0]   # m on the table (world x, y); the robot stands at the origin facing +x
object_yaw: -0.8             # rad about the vertical
