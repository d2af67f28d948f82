# UR5 (6 joints): the motion of ur5_joint_load.yaml in 2 s, with the gentlest ride for what the
# hand carries: the least squared acceleration of a point 10 cm out along the tool flange's
# axis (cost plugin examples/plugins/tool_acceleration, which reads that point's kinematics).
name: ur5_tool_acceleration
model:
  urdf: ../../tests/data/robots/ur5_robot.urdf
trajectory:
  control_points: 20
  samples: 100
  final_time: 2.0
start: [0, -1.2, 1.0, -1.0, -1.57, 0]
goal: [1.2, -0.6, 0.3, -1.5, -0.8, 0.5]
cost:
  plugin: tool_acceleration
  parameters:
    link: tool0
    offset: [0, 0, 0.1]
solver: {backend: ipopt}
