# Hostile input: a list where a path is
model:
  urdf: [arm.urdf]
trajectory:
  samples: 20
  final_time: 2.0
start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}
goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4}
cost:
  plugin: joint_load
