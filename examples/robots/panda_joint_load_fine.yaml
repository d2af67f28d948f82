# Franka Panda joint load on a finer spline and grid: 40 control points, 400 samples.
name: panda_joint_load_fine
model:
  urdf: ../../tests/data/robots/panda.urdf
  locked: {panda_finger_joint1: 0.02, panda_finger_joint2: 0.02}  # the fingers (one mimics the other)
trajectory:
  control_points: 40
  samples: 400
  final_time: 2.0
start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
goal: [1.0, -0.3, 0.5, -1.8, 0.6, 2.2, 0.0]
cost:
  plugin: joint_load
# Ipopt with the exact Hessian is the faster backend on real arms (docs/benchmarks.md, Real
# robots); `--solver slsqp` or `pemo bench --solvers slsqp,ipopt` runs the other.
solver: {backend: ipopt}
