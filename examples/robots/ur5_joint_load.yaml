# UR5 (6 joints): the same motion in 2 s with the least load on the base joint (eq. 16).
name: ur5_joint_load
model:
  urdf: ../../tests/data/robots/ur5_robot.urdf
trajectory:
  control_points: 20
  samples: 100
  final_time: 2.0
start: [0, -1.2, 1.0, -1.0, -1.57, 0]
goal: [1.2, -0.6, 0.3, -1.5, -0.8, 0.5]
cost:
  plugin: joint_load
# Ipopt with the exact Hessian is the faster backend on real arms (docs/benchmarks.md, Real
# robots); `--solver slsqp` or `pemo bench --solvers slsqp,ipopt` runs the other.
solver: {backend: ipopt}
