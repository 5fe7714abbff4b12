<?xml version="1.0"?>
<robot name="broken">
  <link name="base">
    <inertial><mass value="0.1"/>
</robot>
