# Franka Panda (7 joints, fingers locked): fastest motion from its ready pose, t_f free.
name: panda_time_optimal
model:
  urdf: ../../tests/data/robots/panda.urdf
  locked: {panda_finger_joint1: 0.02, panda_finger_joint2: 0.02}  # the fingers (one mimics the other)
trajectory:
  control_points: 20
  samples: 100
  final_time: {free: true, initial: 2.0, min: 0.05, max: 10.0}
start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
goal: [1.0, -0.3, 0.5, -1.8, 0.6, 2.2, 0.0]
cost:
  plugin: time_optimal
# Ipopt with the exact Hessian is the faster backend on real arms (docs/benchmarks.md, Real
# robots); `--solver slsqp` or `pemo bench --solvers slsqp,ipopt` runs the other.
solver: {backend: ipopt}
