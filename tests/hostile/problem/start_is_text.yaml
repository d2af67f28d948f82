# Hostile input: text where joint values are
model:
  urdf: ../../../examples/humanoid_arm/humanoid_arm.urdf
trajectory:
  samples: 20
  final_time: 2.0
start: upright
goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4}
cost:
  plugin: joint_load
