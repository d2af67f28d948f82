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
  # For `--solver ipopt`: pemo's per-sample SR1 Hessian instead of Ipopt's L-BFGS. This cost is
  # smooth and nearly flat, and L-BFGS needs ~1500 iterations here, SR1 ~150 (docs/benchmarks.md).
  # SLSQP ignores it.
  hessian: partitioned_sr1
