# The object's URDF names a mesh that is not there.
object: ../urdf/missing_mesh.urdf
object_position: [0.6, 0.0]
effector: gripper
grasp:
  position: [0.6, 0.0, 0.782]
  approach: [0, 0, -1]
  axis: [0, 1, 0]
