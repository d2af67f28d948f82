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

/// The kinds of limits a solution is checked against: joint limits, and the workspace bounds
/// (joint = the bound's index). Acceleration and jerk hold through the hodograph hulls, so they
/// are checked but never refined.
enum class LimitKind { Position, Velocity, Torque, Workspace, Acceleration, Jerk };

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
/// torque |τ| / τ_max - 1, acceleration |q̈| / q̈_max - 1, jerk |q⃛| / q⃛_max - 1.
struct Violation {
  std::string kind;  ///< "position", "velocity", "torque", "acceleration", "jerk", "workspace"
  double value = 0.0;
  double time = 0.0;  ///< [s]
  int joint = -1;     ///< model joint index (-1: no limit of this kind is finite)
};

/// Worst violations of each kind on the grid of `samples` and between its points (joint -1 and
/// value 0 where no joint has a limit of that kind).
struct Verification {
  Violation position{"position"}, velocity{"velocity"}, torque{"torque"};
  Violation acceleration{"acceleration"}, jerk{"jerk"};
  /// Workspace bounds: [m] how far a bound's point leaves it (negative: the smallest margin),
  /// `joint` the bound's index in TaskSpec::workspace.
  Violation workspace{"workspace"};
  int gridPoints = 0;
  /// Local maxima near a limit that were searched between their neighbouring grid points.
  int peaksSearched = 0;
  /// max(0, largest of the six values).
  double worst() const;
  /// The entry of @p kind.
  Violation& of(LimitKind kind);
  /// Interior times where a limit is violated by more than `tolerance`, for refinement.
  std::vector<GridViolation> violations;
};

/// The motion and its dynamics at any times t [s] in [0, t_f] (one column per time): what the
/// search between grid points evaluates.
using MotionAt = std::function<SolutionSamples(const Eigen::VectorXd& t)>;

/// Checks `samples` against `limits` (jerk where `samples` has it, and then `at` must give it
/// too); collects the violations above `tolerance`. A grid only
/// samples: with `at`, every local maximum of a violation on the grid whose three-point parabola
/// comes within kPeakSearchMargin of the limit is also maximized between its two neighbouring
/// grid points (golden section on `at`), and the worst values, their times and the violations
/// are those of the maxima found.
Verification verify(const SolutionSamples& samples, const LimitSet& limits, double tolerance,
                    const MotionAt& at = {});

/// Adds the workspace bounds of @p spec on the grid of @p samples to @p v (its `workspace`
/// entry, and violations above `tolerance` for refinement); with @p at, the maxima between grid
/// points as verify() does, those within kWorkspaceSearchMargin of their bound.
void verifyWorkspace(const multibody::Model& model, const TaskSpec& spec,
                     const SolutionSamples& samples, double tolerance, Verification& v,
                     const MotionAt& at = {});

/// Normalized distance below a limit within which a grid maximum is searched between grid
/// points. A maximum sampled further below would need a rise between two grid points over a
/// thousand times the largest seen on the examples for q, q̇, τ (6e-5 of the limit), and 17
/// times the largest for the jerk (5.8e-3 on panda_jerk, whose peaks sit at spline knots).
inline constexpr double kPeakSearchMargin = 0.1;

/// [m] distance inside a workspace bound within which a grid maximum of the link point's
/// excursion is searched between grid points: a tool 0.1 m from a table would need to move
/// 0.1 m between two dense-grid points (1e-3 t_f apart by default) to reach it.
inline constexpr double kWorkspaceSearchMargin = 0.1;

}  // namespace pemo::tasks
