<?xml version="1.0"?>
<robot name="no_mass">
  <link name="base">
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
</robot>
