# A 7-joint arm from tests/data/robots for the derivative tests (fingers locked, one mimics).
model:
  urdf: ../data/robots/panda.urdf
  locked: {panda_finger_joint1: 0.02, panda_finger_joint2: 0.02}
trajectory:
  samples: 25
  control_points: 10
  final_time: 3.0
start: [0, -0.5, 0, -2.0, 0, 1.5, 0.5]
goal: [1.0, 0.3, -0.5, -1.2, 0.6, 2.0, -0.4]
cost:
  plugin: joint_load
  parameters: {joint: panda_joint2}
