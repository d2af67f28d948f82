# Romeo's left arm (7 joints): the same motion in 2 s with the least load on its shoulder.
name: romeo_arm_joint_load
model:
  urdf: ../../tests/data/robots/romeo_small.urdf
  active: [LShoulderPitch, LShoulderYaw, LElbowRoll, LElbowYaw, LWristRoll, LWristYaw, LWristPitch]  # the left arm; the rest of the humanoid held
trajectory:
  control_points: 20
  samples: 100
  final_time: 2.0
start: [1.2, 0.2, -0.5, -1.0, -1.0, 0, 0]
goal: [0.2, 0.8, 0.5, -0.3, -1.8, 0.3, 0.5]
cost:
  plugin: joint_load
# Ipopt with the exact Hessian is the faster backend on real arms (docs/benchmarks.md, Real
# robots); `--solver slsqp` or `pemo bench --solvers slsqp,ipopt` runs the other.
solver: {backend: ipopt}
