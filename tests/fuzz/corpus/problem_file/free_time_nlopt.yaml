# Seed for fuzz_problem_file: a free final time with every bound, an NLopt backend option.
model: {urdf: humanoid_arm.urdf}
trajectory:
  final_time: {free: true, initial: 1.0, min: 0.1, max: 5}
start: {shoulder_flexion: 0, shoulder_abduction: 0, elbow: 0}
goal: {shoulder_flexion: 1, shoulder_abduction: 0.5, elbow: 1}
cost: {plugin: time_optimal}
solver: {backend: mma, options: {nlopt.inner_maxeval: 10}, derivatives: finite_difference}
