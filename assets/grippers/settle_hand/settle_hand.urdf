<?xml version="1.0"?>
<!-- written by settle -->
<robot name="settle_hand">
  <link name="palm">
    <visual><geometry><mesh filename="meshes/palm.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/palm.obj"/></geometry></collision>
  </link>
  <link name="thumb_knuckle">
    <visual><geometry><mesh filename="meshes/knuckle.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/knuckle.obj"/></geometry></collision>
  </link>
  <link name="thumb_proximal">
    <visual><geometry><mesh filename="meshes/proximal.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/proximal.obj"/></geometry></collision>
  </link>
  <link name="thumb_distal">
    <visual><geometry><mesh filename="meshes/distal.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/distal.obj"/></geometry></collision>
  </link>
  <link name="finger_1_knuckle">
    <visual><geometry><mesh filename="meshes/knuckle.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/knuckle.obj"/></geometry></collision>
  </link>
  <link name="finger_1_proximal">
    <visual><geometry><mesh filename="meshes/proximal.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/proximal.obj"/></geometry></collision>
  </link>
  <link name="finger_1_distal">
    <visual><geometry><mesh filename="meshes/distal.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/distal.obj"/></geometry></collision>
  </link>
  <link name="finger_2_knuckle">
    <visual><geometry><mesh filename="meshes/knuckle.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/knuckle.obj"/></geometry></collision>
  </link>
  <link name="finger_2_proximal">
    <visual><geometry><mesh filename="meshes/proximal.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/proximal.obj"/></geometry></collision>
  </link>
  <link name="finger_2_distal">
    <visual><geometry><mesh filename="meshes/distal.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/distal.obj"/></geometry></collision>
  </link>
  <joint name="thumb_base_joint" type="fixed">
    <origin xyz="-0.038 0 0.075" rpy="0 0 0"/>
    <parent link="palm"/>
    <child link="thumb_knuckle"/>
  </joint>
  <joint name="thumb_proximal_joint" type="revolute">
    <origin xyz="0 0 0.0165" rpy="0 0 0"/>
    <parent link="thumb_knuckle"/>
    <child link="thumb_proximal"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="10" velocity="1"/>
  </joint>
  <joint name="thumb_distal_joint" type="revolute">
    <origin xyz="0 0 0.0865" rpy="0 0 0"/>
    <parent link="thumb_proximal"/>
    <child link="thumb_distal"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="10" velocity="1"/>
  </joint>
  <joint name="finger_1_knuckle_joint" type="revolute">
    <origin xyz="0.019 0.033 0.075" rpy="0 0 3.141592653589793"/>
    <parent link="palm"/>
    <child link="finger_1_knuckle"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.5707963267948966" effort="10" velocity="1"/>
  </joint>
  <joint name="finger_1_proximal_joint" type="revolute">
    <origin xyz="0 0 0.0165" rpy="0 0 0"/>
    <parent link="finger_1_knuckle"/>
    <child link="finger_1_proximal"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="10" velocity="1"/>
  </joint>
  <joint name="finger_1_distal_joint" type="revolute">
    <origin xyz="0 0 0.0865" rpy="0 0 0"/>
    <parent link="finger_1_proximal"/>
    <child link="finger_1_distal"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="10" velocity="1"/>
  </joint>
  <joint name="finger_2_knuckle_joint" type="revolute">
    <origin xyz="0.019 -0.033 0.075" rpy="0 0 3.141592653589793"/>
    <parent link="palm"/>
    <child link="finger_2_knuckle"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="1.5707963267948966" effort="10" velocity="1"/>
    <mimic joint="finger_1_knuckle_joint" multiplier="1" offset="0"/>
  </joint>
  <joint name="finger_2_proximal_joint" type="revolute">
    <origin xyz="0 0 0.0165" rpy="0 0 0"/>
    <parent link="finger_2_knuckle"/>
    <child link="finger_2_proximal"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="10" velocity="1"/>
  </joint>
  <joint name="finger_2_distal_joint" type="revolute">
    <origin xyz="0 0 0.0865" rpy="0 0 0"/>
    <parent link="finger_2_proximal"/>
    <child link="finger_2_distal"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="10" velocity="1"/>
  </joint>
</robot>
