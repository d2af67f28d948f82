<?xml version="1.0"?>
<!-- Hostile input: a floating joint -->
<robot name="hostile">
  <link name="base"/>
  <link name="upper">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="free" type="floating">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
