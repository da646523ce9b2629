<?xml version="1.0"?>
<!-- written by make_urdf.py -->
<robot name="rssr">
  <link name="base"/>
  <link name="crank">
    <inertial>
      <origin xyz="0.05 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0" ixy="0" ixz="0" iyy="0.00033333333333333343" iyz="0" izz="0.00033333333333333343"/>
    </inertial>
  </link>
  <link name="rod">
    <inertial>
      <origin xyz="0.09880630180955212 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="0.0019675370554560604" iyz="0" izz="0.0019675370554560604"/>
    </inertial>
  </link>
  <link name="rocker">
    <inertial>
      <origin xyz="0.0 0.075 0.0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0009375" ixy="0" ixz="0" iyy="0.0" iyz="0" izz="0.0009375"/>
    </inertial>
  </link>
  <link name="ball2_c">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0" ixz="0" iyy="0.0" iyz="0" izz="0.0"/>
    </inertial>
  </link>
  <link name="rod_end"/>
  <joint name="theta1" type="revolute">
    <parent link="base"/>
    <child link="crank"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-1.2" upper="1.5" effort="12" velocity="6.5"/>
  </joint>
  <link name="ball1_a">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0" ixz="0" iyy="0.0" iyz="0" izz="0.0"/>
    </inertial>
  </link>
  <link name="ball1_b">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0" ixz="0" iyy="0.0" iyz="0" izz="0.0"/>
    </inertial>
  </link>
  <joint name="ball1_x" type="continuous">
    <parent link="crank"/>
    <child link="ball1_a"/>
    <origin xyz="0.1 0.0 0.0" rpy="-0.11971230790029191 0.05951004266532582 -0.6392521831560448"/>
    <axis xyz="1.0 0.0 0.0"/>
  </joint>
  <joint name="ball1_y" type="continuous">
    <parent link="ball1_a"/>
    <child link="ball1_b"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
  </joint>
  <joint name="ball1_z" type="continuous">
    <parent link="ball1_b"/>
    <child link="rod"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
  </joint>
  <joint name="rod_tip" type="fixed">
    <parent link="rod"/>
    <child link="rod_end"/>
    <origin xyz="0.19761260361910424 0.0 0.0" rpy="0 0 0"/>
  </joint>
  <joint name="theta3" type="revolute">
    <parent link="base"/>
    <child link="rocker"/>
    <origin xyz="0.25 0.05 0.2" rpy="0.0 0.0 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit lower="-2.5" upper="0.5" effort="0" velocity="4"/>
  </joint>
  <link name="ball2_a">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0" ixz="0" iyy="0.0" iyz="0" izz="0.0"/>
    </inertial>
  </link>
  <link name="ball2_b">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0" ixz="0" iyy="0.0" iyz="0" izz="0.0"/>
    </inertial>
  </link>
  <joint name="ball2_x" type="continuous">
    <parent link="rocker"/>
    <child link="ball2_a"/>
    <origin xyz="0.0 0.15 0.0" rpy="0.8823993780374957 0.0651431407850089 0.02894678764974571"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit effort="0" velocity="20"/>
  </joint>
  <joint name="ball2_y" type="continuous">
    <parent link="ball2_a"/>
    <child link="ball2_b"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="0" velocity="20"/>
  </joint>
  <joint name="ball2_z" type="continuous">
    <parent link="ball2_b"/>
    <child link="ball2_c"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="0" velocity="20"/>
  </joint>
</robot>
