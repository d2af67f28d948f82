<?xml version="1.0"?>
<!-- Small geared arm for loader and CLI tests: a continuous base joint without <limit>, a
     revolute shoulder with a ROS transmission, a prismatic slide with Drake actuator tags, and
     a tool plate on a fixed joint (merged into the slide's body). -->
<robot name="geared_arm">
  <link name="base"/>
  <link name="turret">
    <inertial><origin xyz="0 0 0.05"/><mass value="2.0"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.008" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="upper">
    <inertial><origin xyz="0.2 0 0" rpy="0 0.3 0"/><mass value="1.5"/>
      <inertia ixx="0.002" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="slider">
    <inertial><origin xyz="0.05 0 0"/><mass value="0.5"/>
      <inertia ixx="0.0005" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="tool">
    <inertial><origin xyz="0 0 0.02"/><mass value="0.25"/>
      <inertia ixx="0.0002" iyy="0.0002" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="yaw" type="continuous">
    <parent link="base"/><child link="turret"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/><child link="upper"/><origin xyz="0 0 0.1" rpy="0.2 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="40" velocity="3"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="upper"/><child link="slider"/><origin xyz="0.4 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-0.1" upper="0.1" effort="200" velocity="0.5"/>
  </joint>
  <joint name="tool_mount" type="fixed">
    <parent link="slider"/><child link="tool"/><origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
  <transmission name="shoulder_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="shoulder_motor"><mechanicalReduction>120</mechanicalReduction></actuator>
  </transmission>
  <transmission type="SimpleTransmission" name="slide_trans">
    <joint name="slide"/>
    <actuator name="slide_motor">
      <drake:gear_ratio value="30"/>
      <drake:rotor_inertia value="2.5e-5"/>
    </actuator>
  </transmission>
</robot>
