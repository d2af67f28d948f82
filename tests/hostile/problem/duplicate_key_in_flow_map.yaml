# Hostile input: a joint given twice in a flow mapping
model:
  urdf: ../../../examples/humanoid_arm/humanoid_arm.urdf
trajectory:
  samples: 20
start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}
goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4, elbow: 0}
cost:
  plugin: joint_load
