<?xml version="1.0"?>
<!--
  The 3-DOF humanoid arm of Lichtenecker, Kroeg, Gattringer, Mueller, "Several Approaches for
  the Optimization of Arm Motions of Humanoids": shoulder flexion and abduction, elbow flexion,
  on a fixed torso whose frame has z up (x forward, y to the left; this is the left arm).
  Joint limits are the paper's. Masses, lengths, inertias and drives are NOT published in the
  paper; the values here are plausible assumptions for a human-sized humanoid with geared drives,
  documented in docs/humanoid-arm.md. At q = 0 the arm hangs straight down.
-->
<robot name="humanoid_arm" xmlns:drake="http://drake.mit.edu">
  <link name="torso"/>

  <!-- q1: flexion swings the arm forward for q1 > 0 (about -y). -->
  <joint name="shoulder_flexion" type="revolute">
    <parent link="torso"/>
    <child link="shoulder"/>
    <origin xyz="0 0.2 0.4" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5707963267948966" upper="3.141592653589793" velocity="12.6" effort="415"/>
  </joint>

  <!-- Shoulder housing with the abduction drive. -->
  <link name="shoulder">
    <inertial>
      <origin xyz="0 0.05 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0030" ixy="0" ixz="0" iyy="0.0020" iyz="0" izz="0.0030"/>
    </inertial>
  </link>

  <!-- q2: abduction raises the arm sideways (towards +y) for q2 > 0 (about +x). -->
  <joint name="shoulder_abduction" type="revolute">
    <parent link="shoulder"/>
    <child link="upper_arm"/>
    <origin xyz="0 0.08 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="3.141592653589793" velocity="6.3" effort="480"/>
  </joint>

  <!-- Upper arm, 0.30 m, with the elbow drive at its distal end. -->
  <link name="upper_arm">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.0200" ixy="0" ixz="0" iyy="0.0200" iyz="0" izz="0.0025"/>
    </inertial>
  </link>

  <!-- q3: elbow flexion bends the forearm forward for q3 > 0 (about -y). -->
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 -0.30" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.356194490192345" velocity="12.6" effort="165"/>
  </joint>

  <!-- Forearm and hand, 0.35 m. -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.0212" ixy="0" ixz="0" iyy="0.0212" iyz="0" izz="0.0016"/>
    </inertial>
  </link>

  <!-- Geared drives: gear ratio i and axial rotor inertia J_r (reflected: i^2 J_r). J_r is the
       assumed motors' (1.0e-4, 1.2e-4, 3.0e-5 kg m^2) times rotor scale 45.7, the one factor
       calibrated by scripts/calibrate_arm.py so that the time-optimal motion takes the paper's
       0.83 s (docs/humanoid-arm.md). -->
  <transmission name="shoulder_flexion_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder_flexion">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="shoulder_flexion_motor">
      <mechanicalReduction>100</mechanicalReduction>
      <drake:rotor_inertia value="0.00457"/>
    </actuator>
  </transmission>
  <transmission name="shoulder_abduction_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder_abduction">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="shoulder_abduction_motor">
      <mechanicalReduction>100</mechanicalReduction>
      <drake:rotor_inertia value="0.005484"/>
    </actuator>
  </transmission>
  <transmission name="elbow_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="elbow">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="elbow_motor">
      <mechanicalReduction>100</mechanicalReduction>
      <drake:rotor_inertia value="0.001371"/>
    </actuator>
  </transmission>
</robot>
