# Hostile input: position limits on a continuous joint
model:
  urdf: ../../multibody/urdf/geared_arm.urdf
trajectory:
  samples: 20
  final_time: 2.0
start: [0, 0, 0]
goal: [0.5, 0.5, 0.1]
cost:
  plugin: joint_load
limits:
  yaw: {lower: -1, upper: 1, velocity: 2, effort: 5}
