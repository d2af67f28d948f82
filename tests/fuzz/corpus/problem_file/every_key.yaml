# Seed for fuzz_problem_file: every key of docs/problem-file.md once, so mutations start from
# inside each section's checks rather than having to discover the key names first.
name: every_key
model:
  urdf: humanoid_arm.urdf
  active: [shoulder_flexion, elbow]
  locked: {shoulder_abduction: 0.1}
  gravity: [0, 0, -9.81]
  actuators: {elbow: {rotor_inertia: 1e-4, gear_ratio: 100}}
trajectory:
  degree: 5
  control_points: 12
  samples: 50
  final_time: {value: 1.5}
  zero_end_acceleration: true
  initial_perturbation: 0.01
  seed: 7
start: [-pi/4, 0]
goal: {shoulder_flexion: pi/4, elbow: 3*pi/8}
support_points:
  - {time: 0.3, q: [0, 0.2]}
  - {time: 0.6, q: {shoulder_flexion: 0.5, elbow: 0.4}}
limits:
  elbow: {lower: 0, upper: 2.3, velocity: 10, effort: 150}
  shoulder_flexion: {effort: 400}
constraints: {torque: true, position_hull: false, velocity_hull: true, position: true, velocity: false}
cost:
  plugin: joint_load
  parameters: {joint: shoulder_flexion, weights: [1, 1, 1, 0.5, 0.5, 0.5, 0], note: [a, {b: c}]}
solver:
  backend: ipopt
  options: {tolerance: 1e-8, constraint_tolerance: 1e-7, max_iterations: 300, max_wall_time: 60, print_level: 0, ipopt.mu_strategy: adaptive}
  derivatives: exact
verify: {density: 20, refine: true, max_rounds: 4, tolerance: 1e-6}
