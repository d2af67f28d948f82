# Hostile input: a torque limit below the static gravity torque at the start, where zero_end_acceleration forces qd = qdd = 0
model:
  urdf: ../../../examples/humanoid_arm/humanoid_arm.urdf
trajectory:
  samples: 20
  final_time: 2.0
  zero_end_acceleration: true
start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}
goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4}
cost:
  plugin: joint_load
limits:
  shoulder_flexion: {effort: 5}
