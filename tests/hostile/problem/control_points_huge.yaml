# Hostile input: a million control points
model:
  urdf: ../../../examples/humanoid_arm/humanoid_arm.urdf
trajectory:
  control_points: 1000000
  final_time: 2.0
start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}
goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4}
cost:
  plugin: joint_load
