# Solver fault: the cost throws from its 11th evaluation on (the misbehaving test cost of
# tests/plugins/bad, found with --plugin-path). Its healthy value L = t makes J = t_f^2 / 2.
model:
  urdf: ../../../examples/humanoid_arm/humanoid_arm.urdf
trajectory:
  samples: 20
  final_time: {free: true, initial: 2.0}
start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}
goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4}
cost:
  plugin: test_misbehaving
  parameters: {fail: throw, after: 10}
verify: {refine: false}
solver:
  # The fault counts the cost's calls. The exact Hessian (Ipopt's default) differentiates this
  # cost's gradient, dozens of calls per sample, so the fault would strike inside the first
  # Hessian instead of after a few iterations.
  hessian: limited_memory
