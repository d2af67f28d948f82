# TALOS left arm (6 joints, gripper locked): the same motion in 2 s with the least load on its shoulder.
name: talos_arm_joint_load
model:
  urdf: ../../tests/data/robots/talos_left_arm.urdf
  locked: {gripper_left_joint: 0}  # the gripper (1 N m drive)
trajectory:
  control_points: 20
  samples: 100
  final_time: 2.0
start: [0.3, 0.0, -0.5, 0.0, 0.0, 0.0]
goal: [1.3, 0.8, -1.5, 0.6, -0.5, 0.4]
cost:
  plugin: joint_load
# Ipopt with the exact Hessian is the faster backend on real arms (docs/benchmarks.md, Real
# robots); `--solver slsqp` or `pemo bench --solvers slsqp,ipopt` runs the other.
solver: {backend: ipopt}
