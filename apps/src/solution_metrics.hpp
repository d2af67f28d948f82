#pragma once

/// @file solution_metrics.hpp
/// What the paper's claims are about, measured on the dense grid of a solution: how close the
/// motion comes to each limit and how hard it pulls on the first joint.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "pemo/tasks/solution_samples.hpp"
#include "pemo/tasks/task_spec.hpp"

namespace pemo::app {

/// A limit counts as active when the motion reaches this fraction of it.
inline constexpr double kActiveFraction = 0.99;

struct SolutionMetrics {
  std::vector<std::string> joints;
  Eigen::VectorXd peakTorque;    ///< max |τ_j| / τ_max,j [-] (0 for an infinite limit)
  Eigen::VectorXd peakVelocity;  ///< max |q̇_j| / q̇_max,j [-] (0 for an infinite limit)
  /// Closest approach to a position bound away from the ends (start and goal may sit on a
  /// bound): 1 - min distance / (q_max - q_min) over t in [2 %, 98 %] of t_f [-].
  Eigen::VectorXd positionReach;
  std::string wrenchJoint;  ///< the coupling whose loads are measured
  double peakForce = 0.0;   ///< max |f| of its wrench [N]
  double peakMoment = 0.0;  ///< max |m| of its wrench [N m]
  /// Sign of q_0(t) - q_0(0) over (0, earlyFraction * t_f]: -1 if negative at every grid time
  /// there, +1 if positive at every one, 0 otherwise.
  int initialDirection = 0;
  double earlyFraction = 0.05;

  /// Largest peak of motor limits (torque and velocity) over all joints.
  double peakMotor() const;
  /// Joints whose normalized torque peak reaches kActiveFraction.
  int activeTorqueCount() const;
  /// "torque: a, b; velocity: c; position: d" for every kind of limit reached, or "none".
  std::string activeLimits() const;
};

/// Measures `samples` (joints in model order, named `joints`) against `limits`; the wrench is
/// that of joint `wrenchIndex`.
/// @throws pemo::InputError on mismatched sizes.
SolutionMetrics solutionMetrics(const tasks::SolutionSamples& samples,
                                const std::vector<std::string>& joints,
                                const tasks::LimitSet& limits, int wrenchIndex = 0);

}  // namespace pemo::app
