# Paper §3.1 / §5.1: reach the goal as fast as the drives allow (eq. 7), t_f free.
name: time_optimal
model:
  urdf: humanoid_arm.urdf
trajectory:
  degree: 4
  control_points: 20
  samples: 100
  final_time: {free: true, initial: 2.0, min: 0.05, max: 10.0}
start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}
goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4}
cost:
  plugin: time_optimal
solver:
  backend: slsqp
  # With `--solver ipopt` the exact Lagrangian Hessian is the default: the curvature here is all
  # from the active torque limits and indefinite, which quasi-Newton updates hold badly
  # (docs/benchmarks.md, Exact Hessian, has the iterations of each option).
