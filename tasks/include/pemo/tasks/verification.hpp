#pragma once

/// @file verification.hpp
/// The check after every solve: the worst normalized violation of each kind of limit on a dense
/// grid and at the maxima between its points, never the backend's word.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/tasks/solution_samples.hpp"
#include "pemo/tasks/task_spec.hpp"

namespace pemo::tasks {

/// The three kinds of limits a solution is checked against.
enum class LimitKind { Position, Velocity, Torque };

/// A time where one limit of one joint is violated by more than the tolerance, at a local
/// maximum of that violation over time.
struct GridViolation {
  double tau = 0.0;  ///< normalized time in (0, 1)
  LimitKind kind = LimitKind::Torque;
  int joint = -1;  ///< model joint index
};

/// The worst point of one kind of limit. `value` is the normalized violation, <= 0 when the
/// limit holds everywhere (then it is the smallest margin, e.g. -0.2 = 20 % below the limit):
/// position (q - q_max or q_min - q) / (q_max - q_min), velocity |q̇| / q̇_max - 1,
/// torque |τ| / τ_max - 1.
struct Violation {
  std::string kind;  ///< "position", "velocity" or "torque"
  double value = 0.0;
  double time = 0.0;  ///< [s]
  int joint = -1;     ///< model joint index (-1: no limit of this kind is finite)
};

/// Worst violations of the three kinds on the grid of `samples` and between its points.
struct Verification {
  Violation position, velocity, torque;
  int gridPoints = 0;
  /// Local maxima near a limit that were searched between their neighbouring grid points.
  int peaksSearched = 0;
  /// max(0, largest of the three values).
  double worst() const;
  /// Interior times where a limit is violated by more than `tolerance`, for refinement.
  std::vector<GridViolation> violations;
};

/// The motion and its dynamics at any times t [s] in [0, t_f] (one column per time): what the
/// search between grid points evaluates.
using MotionAt = std::function<SolutionSamples(const Eigen::VectorXd& t)>;

/// Checks `samples` against `limits`; collects the violations above `tolerance`. A grid only
/// samples: with `at`, every local maximum of a violation on the grid whose three-point parabola
/// comes within kPeakSearchMargin of the limit is also maximized between its two neighbouring
/// grid points (golden section on `at`), and the worst values, their times and the violations
/// are those of the maxima found.
Verification verify(const SolutionSamples& samples, const LimitSet& limits, double tolerance,
                    const MotionAt& at = {});

/// Normalized distance below a limit within which a grid maximum is searched between grid
/// points. A maximum sampled further below would need a rise between two grid points over a
/// thousand times the largest seen on the examples (6e-5 of the limit).
inline constexpr double kPeakSearchMargin = 0.1;

}  // namespace pemo::tasks
