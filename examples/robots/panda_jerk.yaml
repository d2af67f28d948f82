# Franka Panda (7 joints, fingers locked): the fastest motion of panda_time_optimal under the
# acceleration limits of Franka's datasheet (rad/s^2) and a jerk limit of 300 rad/s^3 per joint
# (the datasheet allows 3750-10000; 300 is a gentle motion for a carried load), held for every
# t through the control points of q̈'s and the jerk's hodographs.
name: panda_jerk
model:
  urdf: ../../tests/data/robots/panda.urdf
  locked: {panda_finger_joint1: 0.02, panda_finger_joint2: 0.02}  # the fingers (one mimics the other)
trajectory:
  control_points: 20
  samples: 100
  final_time: {free: true, initial: 2.0, min: 0.05, max: 10.0}
start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
goal: [1.0, -0.3, 0.5, -1.8, 0.6, 2.2, 0.0]
limits:
  panda_joint1: {acceleration: 15, jerk: 300}
  panda_joint2: {acceleration: 7.5, jerk: 300}
  panda_joint3: {acceleration: 10, jerk: 300}
  panda_joint4: {acceleration: 12.5, jerk: 300}
  panda_joint5: {acceleration: 15, jerk: 300}
  panda_joint6: {acceleration: 20, jerk: 300}
  panda_joint7: {acceleration: 20, jerk: 300}
cost:
  plugin: time_optimal
# Ipopt with the exact Hessian is the faster backend on real arms (docs/benchmarks.md, Real
# robots); `--solver slsqp` or `pemo bench --solvers slsqp,ipopt` runs the other.
solver: {backend: ipopt}
