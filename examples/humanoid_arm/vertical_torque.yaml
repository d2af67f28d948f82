# Paper §3.3 / §5.3: maximize the squared vertical torque on the torso, (_1Q^c_6)^2 (eq. 17),
# t_f = 2 s (minimizes its negative).
name: vertical_torque
model:
  urdf: humanoid_arm.urdf
trajectory:
  degree: 4
  control_points: 20
  samples: 100
  final_time: 2.0
start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}
goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4}
# The maximization saturates the velocities for long stretches; the default convex-hull bound on
# them is conservative there (it gave up half of the torque), so this task samples them as the
# paper does (eq. 13) and lets refinement close the gaps between samples.
constraints:
  velocity: true
  velocity_hull: false
cost:
  plugin: vertical_torque
  parameters: {joint: shoulder_flexion}
solver:
  backend: slsqp
  # For `--solver ipopt`: Ipopt's L-BFGS rather than the exact Hessian (the default): measured,
  # it reaches the same optimum in fewer iterations here (docs/benchmarks.md, Exact Hessian).
  # Maximizing a square makes the Lagrangian indefinite. SLSQP then runs unscaled (with `exact`
  # it scales its variables by that Hessian: fewer evaluations, not less time, docs/benchmarks.md).
  hessian: limited_memory
