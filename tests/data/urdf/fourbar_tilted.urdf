<?xml version="1.0"?>
<!-- written by make_urdf.py -->
<robot name="fourbar_tilted">
  <link name="base"/>
  <link name="crank">
    <inertial>
      <origin xyz="0.043004466910252365 0.023493447347475768 0.009933466539753062" rpy="0.3 -0.2 0.5"/>
      <mass value="0.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.00041666666666666675" iyz="0" izz="0.00041666666666666675"/>
    </inertial>
    <visual><geometry><mesh filename="package://bars/crank.stl"/></geometry></visual>
  </link>
  <link name="coupler">
    <inertial>
      <origin xyz="0.15051563418588326 0.08222706571616517 0.03476713288913571" rpy="0.3 -0.2 0.5"/>
      <mass value="1.0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.010208333333333331" iyz="0" izz="0.010208333333333331"/>
    </inertial>
    <visual><geometry><mesh filename="package://bars/coupler.stl"/></geometry></visual>
  </link>
  <link name="rocker">
    <inertial>
      <origin xyz="0.08600893382050473 0.046986894694951535 0.019866933079506124" rpy="0.3 -0.2 0.5"/>
      <mass value="0.8"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.0026666666666666674" iyz="0" izz="0.0026666666666666674"/>
    </inertial>
    <visual><geometry><mesh filename="package://bars/rocker.stl"/></geometry></visual>
  </link>
  <link name="coupler_end"/>
  <link name="rocker_end"/>
  <joint name="theta1" type="revolute">
    <parent link="base"/>
    <child link="crank"/>
    <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
    <axis xyz="-0.02488177918333981 -0.3503364588118942 0.9362933635841992"/>
    <limit lower="-3.14159" upper="3.14159" effort="10" velocity="5"/>
  </joint>
  <joint name="theta2" type="revolute">
    <parent link="crank"/>
    <child link="coupler"/>
    <origin xyz="0.08600893382050473 0.046986894694951535 0.019866933079506124" rpy="0 0 0"/>
    <axis xyz="-0.02488177918333981 -0.3503364588118942 0.9362933635841992"/>
    <limit lower="-3.14159" upper="3.14159" effort="10" velocity="5"/>
  </joint>
  <joint name="theta3" type="revolute">
    <parent link="base"/>
    <child link="rocker"/>
    <origin xyz="0.2580268014615142 0.1409606840848546 0.05960079923851836" rpy="0 0 0"/>
    <axis xyz="-0.02488177918333981 -0.3503364588118942 0.9362933635841992"/>
    <limit lower="-3.14159" upper="3.14159" effort="10" velocity="5"/>
  </joint>
  <joint name="coupler_tip" type="fixed">
    <parent link="coupler"/>
    <child link="coupler_end"/>
    <origin xyz="0.3010312683717665 0.16445413143233034 0.06953426577827142" rpy="0 0 0"/>
  </joint>
  <joint name="rocker_tip" type="fixed">
    <parent link="rocker"/>
    <child link="rocker_end"/>
    <origin xyz="0.17201786764100946 0.09397378938990307 0.03973386615901225" rpy="0 0 0"/>
  </joint>
</robot>
