<?xml version="1.0"?>
<!-- written by make_urdf.py -->
<robot name="fivebar_wild_masses">
  <link name="base"/>
  <link name="proximal1">
    <inertial>
      <origin xyz="0.1 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="650000.0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="2166.666666666667" iyz="0" izz="2166.666666666667"/>
    </inertial>
    <visual><geometry><mesh filename="package://bars/proximal1.stl"/></geometry></visual>
  </link>
  <link name="distal1">
    <inertial>
      <origin xyz="0.15 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.0004"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="3e-06" iyz="0" izz="3e-06"/>
    </inertial>
    <visual><geometry><mesh filename="package://bars/distal1.stl"/></geometry></visual>
  </link>
  <link name="proximal2">
    <inertial>
      <origin xyz="0.1 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="650000.0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="2166.666666666667" iyz="0" izz="2166.666666666667"/>
    </inertial>
    <visual><geometry><mesh filename="package://bars/proximal2.stl"/></geometry></visual>
  </link>
  <link name="distal2">
    <inertial>
      <origin xyz="0.15 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.0004"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="3e-06" iyz="0" izz="3e-06"/>
    </inertial>
    <visual><geometry><mesh filename="package://bars/distal2.stl"/></geometry></visual>
  </link>
  <link name="tip1"/>
  <link name="tip2"/>
  <joint name="theta1" type="revolute">
    <parent link="base"/>
    <child link="proximal1"/>
    <origin xyz="-0.1 0.0 0.0" rpy="0 0 0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-3.14159" upper="3.14159" effort="10" velocity="5"/>
  </joint>
  <joint name="theta2" type="revolute">
    <parent link="base"/>
    <child link="proximal2"/>
    <origin xyz="0.1 0.0 0.0" rpy="0 0 0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-3.14159" upper="3.14159" effort="10" velocity="5"/>
  </joint>
  <joint name="phi1" type="continuous">
    <parent link="proximal1"/>
    <child link="distal1"/>
    <origin xyz="0.2 0.0 0.0" rpy="0 0 0"/>
    <axis xyz="0.0 0.0 1.0"/>
  </joint>
  <joint name="phi2" type="continuous">
    <parent link="proximal2"/>
    <child link="distal2"/>
    <origin xyz="0.2 0.0 0.0" rpy="0 0 0"/>
    <axis xyz="0.0 0.0 1.0"/>
  </joint>
  <joint name="tip1_frame" type="fixed">
    <parent link="distal1"/>
    <child link="tip1"/>
    <origin xyz="0.3 0.0 0.0" rpy="0 0 0"/>
  </joint>
  <joint name="tip2_frame" type="fixed">
    <parent link="distal2"/>
    <child link="tip2"/>
    <origin xyz="0.3 0.0 0.0" rpy="0 0 0"/>
  </joint>
</robot>
