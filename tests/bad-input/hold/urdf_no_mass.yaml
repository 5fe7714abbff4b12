# The object's URDF has a moving link without mass.
object: ../urdf/no_mass.urdf
object_position: [0.6, 0.0]
effector: gripper
grasp:
  position: [0.6, 0.0, 0.782]
  approach: [0, 0, -1]
  axis: [0, 1, 0]
