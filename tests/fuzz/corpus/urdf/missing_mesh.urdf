<?xml version="1.0"?>
<robot name="missing_mesh">
  <link name="base">
    <inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
    <visual><geometry><mesh filename="no_such_mesh.obj"/></geometry></visual>
    <collision><geometry><mesh filename="no_such_mesh.obj"/></geometry></collision>
  </link>
</robot>
