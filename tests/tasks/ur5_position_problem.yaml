# A goal position of a point 10 cm out of the UR5's tool flange, within 5 mm per axis, no
# orientation: the pose rows of the derivative tests without the orientation part.
model:
  urdf: ../data/robots/ur5_robot.urdf
trajectory:
  samples: 25
  control_points: 10
  final_time: {free: true, initial: 2.0, min: 0.1, max: 10.0}
start: [0, -1.2, 1.0, -1.0, -1.57, 0]
goal:
  link: wrist_3_link
  point: [0, 0.1, 0]
  position: [0.2, 0.8, 0.35]
  tolerance: {position: 0.005}
cost:
  plugin: joint_load
