# Solver fault: the wall-time limit (5 ms) ends the solve long before it converges (the full
# joint-load problem takes about 40 ms with slsqp and 0.5 s with ipopt on one core; 50 ms
# stopped being enough once SLSQP screened its rows).
model:
  urdf: ../../../examples/humanoid_arm/humanoid_arm.urdf
trajectory:
  samples: 100
  final_time: 2.0
start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}
goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4}
cost:
  plugin: joint_load
solver:
  options: {max_wall_time: 0.005}
