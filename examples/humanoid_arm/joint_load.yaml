# Paper §3.2 / §5.2: minimize the load on the torso coupling, _1Q^cT _1Q^c (eq. 16), t_f = 2 s.
name: joint_load
model:
  urdf: humanoid_arm.urdf
trajectory:
  degree: 4
  control_points: 20
  samples: 100
  final_time: 2.0
start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}
goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4}
cost:
  plugin: joint_load
  parameters: {joint: shoulder_flexion}
solver:
  backend: slsqp
  # With `--solver ipopt` the exact Lagrangian Hessian is the default; on this smooth, nearly
  # flat cost it needs far fewer iterations than the quasi-Newton options (docs/benchmarks.md,
  # Exact Hessian).
