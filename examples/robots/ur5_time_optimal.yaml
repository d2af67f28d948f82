# UR5 (6 joints): reach the goal as fast as the drives allow, t_f free; every joint moves 0.5-1.2 rad.
name: ur5_time_optimal
model:
  urdf: ../../tests/data/robots/ur5_robot.urdf
trajectory:
  control_points: 20
  samples: 100
  final_time: {free: true, initial: 2.0, min: 0.05, max: 10.0}
start: [0, -1.2, 1.0, -1.0, -1.57, 0]
goal: [1.2, -0.6, 0.3, -1.5, -0.8, 0.5]
cost:
  plugin: time_optimal
# Ipopt with the exact Hessian is the faster backend on real arms (docs/benchmarks.md, Real
# robots); `--solver slsqp` or `pemo bench --solvers slsqp,ipopt` runs the other.
solver: {backend: ipopt}
