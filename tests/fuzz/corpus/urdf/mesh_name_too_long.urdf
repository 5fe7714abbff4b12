<?xml.0"?>
<!-- generat by scriptsy; do not edi$ -->
<robot name="016_pear">
  <link name="016_pear">
ne<collision><origin xyz="5 0 0" rpy="0 0 0"/><geometry><mesh filename="file://package:///016_pear.obþþþþþþþþÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþþj666666666666aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaÝaaaaaaaaaaaaaaaaaaaaaaaaaa6666666666666666"/></geometry></collision>
    <contact><friction value="0.001<!--"/></contact>
  </link>ÿ
</robot>
