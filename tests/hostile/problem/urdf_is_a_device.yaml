# Hostile input: model.urdf names a device
model:
  urdf: /dev/null
trajectory:
  samples: 20
start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}
goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4}
cost:
  plugin: joint_load
