# Solver fault: start, goal and limits all look fine, but the swing of 90 degrees in 0.16 s
# needs more torque than the drives have; Ipopt 3.11 ends in Infeasible_Problem_Detected.
model:
  urdf: ../../../examples/humanoid_arm/humanoid_arm.urdf
trajectory:
  samples: 10
  control_points: 10
  final_time: 0.16
start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}
goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4}
cost:
  plugin: joint_load
solver:
  backend: ipopt
verify: {refine: false}
