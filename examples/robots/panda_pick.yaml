# Franka Panda (7 joints, fingers locked): lift an object off a table and bring it to the arm's
# ready pose as fast as the drives allow (t_f free). The start is where the hand holds the object:
# a pose of the hand (its fingertip centre 10 cm out of the hand frame, pointing down), so the
# start joint values are an inverse-kinematics solution; half way the arm passes through a
# lifted posture given as joint values (joints 2, 4 and 6 only), and the fingertips stay 2 cm
# above the table top (z = 0) all the way.
name: panda_pick
model:
  urdf: ../../tests/data/robots/panda.urdf
  locked: {panda_finger_joint1: 0.02, panda_finger_joint2: 0.02}
trajectory:
  control_points: 20
  samples: 100
  final_time: {free: true, initial: 2.0, min: 0.05, max: 10.0}
start:
  link: panda_hand
  point: [0, 0, 0.1]
  position: [0.5, -0.3, 0.05]
  orientation: {rpy: [3.14159265358979, 0, 0]}
  guess: [-0.5, 0.6, 0, -2.0, 0, 2.6, 0.3]
goal: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
via_points:
  - {time: 0.5, q: {panda_joint2: -0.2, panda_joint4: -2.2, panda_joint6: 2.0}}
workspace:
  - {link: panda_hand, point: [0, 0, 0.1], plane: {point: [0, 0, 0.02], normal: [0, 0, 1]}}
cost:
  plugin: time_optimal
# Ipopt with the exact Hessian is the faster backend on real arms (docs/benchmarks.md, Real
# robots); `--solver slsqp` or `pemo bench --solvers slsqp,ipopt` runs the other.
solver: {backend: ipopt}
