# UR5 (6 joints): bring the tool flange (link tool0) to a pose in 2 s with the least load on the
# base joint, through a via point at half time, while a tool tip 5 cm out of the flange stays
# above a table top at z = 0.35 m. The joint goal is the solve's; the initial guess ends at an
# inverse-kinematics solution of the pose and passes through one of the via point.
name: ur5_pose
model:
  urdf: ../../tests/data/robots/ur5_robot.urdf
trajectory:
  control_points: 20
  samples: 100
  final_time: 2.0
start: [0, -1.2, 1.0, -1.0, -1.57, 0]
goal:
  link: tool0
  position: [0.15, 0.83, 0.41]
  orientation: {quaternion: [-0.0816, 0.8528, -0.3493, -0.3795]}
  guess: [1.2, -0.6, 0.3, -1.5, -0.8, 0.5]
via_points:
  - {link: tool0, position: [0.5, 0.52, 0.55], time: 0.5}
workspace:
  - {link: tool0, point: [0, 0, 0.05], plane: {point: [0, 0, 0.35], normal: [0, 0, 1]}}
cost:
  plugin: joint_load
# Ipopt with the exact Hessian is the faster backend on real arms (docs/benchmarks.md, Real
# robots); `--solver slsqp` or `pemo bench --solvers slsqp,ipopt` runs the other.
solver: {backend: ipopt}
