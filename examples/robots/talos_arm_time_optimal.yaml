# TALOS left arm (6 joints from the shoulder, gripper locked): fastest motion, t_f free.
name: talos_arm_time_optimal
model:
  urdf: ../../tests/data/robots/talos_left_arm.urdf
  locked: {gripper_left_joint: 0}  # the gripper (1 N m drive)
trajectory:
  control_points: 20
  samples: 100
  final_time: {free: true, initial: 2.0, min: 0.05, max: 10.0}
start: [0.3, 0.0, -0.5, 0.0, 0.0, 0.0]
goal: [1.3, 0.8, -1.5, 0.6, -0.5, 0.4]
cost:
  plugin: time_optimal
# Ipopt with the exact Hessian is the faster backend on real arms (docs/benchmarks.md, Real
# robots); `--solver slsqp` or `pemo bench --solvers slsqp,ipopt` runs the other.
solver: {backend: ipopt}
