# The UR5 between joint values through a tool pose (position and orientation, within tolerances)
# and a wrist joint's value, both at free times, and two joints' values at 0.7: the free via
# rows of the derivative tests and of a solve. The pose is the tool's at
# q = (0.6, -0.9, 0.7, -1.2, -1.2, 0.25). The free times start at 0.7/3 and 1.4/3.
model:
  urdf: ../data/robots/ur5_robot.urdf
trajectory:
  samples: 30
  control_points: 12
  final_time: 2.0
start: [0, -1.2, 1.0, -1.0, -1.57, 0]
goal: [1.2, -0.6, 0.3, -1.5, -0.8, 0.5]
via_points:
  - link: tool0
    position: [0.523077, 0.526239, 0.408323]
    orientation: {quaternion: [0.013678, 0.793430, -0.574202, -0.201430]}
    tolerance: {position: 0.001, orientation: 0.01}
  - {q: {wrist_1_joint: -1.1}, tolerance: 0.01}
  - {q: {shoulder_pan_joint: 0.9, elbow_joint: 0.5}, time: 0.7}
cost:
  plugin: joint_load
