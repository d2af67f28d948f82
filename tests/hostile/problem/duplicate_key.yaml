# Hostile input: a key given twice (yaml-cpp would keep the first, silently)
model:
  urdf: ../../../examples/humanoid_arm/humanoid_arm.urdf
trajectory:
  samples: 20
  final_time: 2.0
  samples: 200
start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}
goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4}
cost:
  plugin: joint_load
