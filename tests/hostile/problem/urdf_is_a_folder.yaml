# Hostile input: model.urdf names a folder
model:
  urdf: ../urdf
trajectory:
  samples: 20
start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}
goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4}
cost:
  plugin: joint_load
