# Hostile input: an optimized continuous joint without velocity and effort limits
model:
  urdf: ../../multibody/urdf/geared_arm.urdf
trajectory:
  samples: 20
  final_time: 2.0
start: [0, 0, 0]
goal: [0.5, 0.5, 0.1]
cost:
  plugin: joint_load
