<?xml version="1.0"?>
<!-- Point-mass links, as in many published humanoid models: mass > 0 and zero rotational
     inertia (the forearm's is zero, the upper arm's is semi-definite: a thin rod along x). Every
     joint still moves mass off its axis, so the joint-space mass matrix is regular. -->
<robot name="point_mass_arm">
  <link name="torso"/>
  <link name="shoulder_link">
    <inertial><origin xyz="0 0.05 0"/><mass value="0.8"/>
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="upper_arm">
    <inertial><origin xyz="0.15 0 0"/><mass value="2.0"/>
      <inertia ixx="0" iyy="0.015" izz="0.015" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="forearm">
    <inertial><origin xyz="0.12 0 0.01"/><mass value="1.2"/>
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="flexion" type="revolute">
    <parent link="torso"/><child link="shoulder_link"/><origin xyz="0 0 1.4"/>
    <axis xyz="1 0 0"/><limit lower="-1.5" upper="3" effort="100" velocity="5"/>
  </joint>
  <joint name="abduction" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm"/><origin xyz="0 0.1 0" rpy="0 0 0.3"/>
    <axis xyz="0 0 1"/><limit lower="0" upper="3" effort="100" velocity="5"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/><child link="forearm"/><origin xyz="0.3 0 0"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="2.3" effort="50" velocity="5"/>
  </joint>
</robot>
