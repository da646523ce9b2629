<?xml version="1.0"?>
<!-- A serial chain whose joint origins have pitches at and near +-pi/2 (gimbal lock of roll-pitch-yaw):
     tests/test_urdf.cpp (Urdf.OriginRotationsNearGimbalLockAreKept) checks the imported frames against the
     products of the rpy written here; j5's roll of 0 is written as no rot_x
     (cli.urdf_zero_roll_kept). Inertias are illustrative. -->
<robot name="gimbal_chain">
  <link name="base"/>
  <link name="l1"><inertial><origin xyz="0.05 0.01 0" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.004"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.1" rpy="0.3 1.567 0.2"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="5"/></joint>
  <link name="l2"><inertial><origin xyz="0.05 0.01 0" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.004"/></inertial></link>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.2 0 0" rpy="0.1 1.5707963267948966 -0.4"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="5"/></joint>
  <link name="l3"><inertial><origin xyz="0.05 0.01 0" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.004"/></inertial></link>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0 0.15 0.05" rpy="-0.2 -1.5705 0.7"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="5"/></joint>
  <link name="l4"><inertial><origin xyz="0.05 0.01 0" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.004"/></inertial></link>
  <joint name="j4" type="revolute"><parent link="l3"/><child link="l4"/><origin xyz="0.1 -0.05 0.2" rpy="0.5 0.4 -0.3"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="5"/></joint>
  <link name="l5"><inertial><origin xyz="0.05 0.01 0" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.004"/></inertial></link>
  <joint name="j5" type="revolute"><parent link="l4"/><child link="l5"/><origin xyz="0.1 0 0" rpy="0 0.5 0.5"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="5"/></joint>
</robot>
