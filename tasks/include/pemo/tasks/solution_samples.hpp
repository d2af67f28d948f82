#pragma once

/// @file solution_samples.hpp
/// A trajectory and its dynamics on a uniform time grid: what verification checks and what
/// trajectory.csv holds.

#include <vector>

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/multibody/model.hpp"
#include "pemo/spline/joint_trajectory.hpp"

namespace pemo::tasks {

/// Column m is time t(m); rows are joints in model order. SI units.
struct SolutionSamples {
  Eigen::VectorXd t;                ///< M times [s], uniform, t(0) = 0, t(M-1) = t_f
  Eigen::MatrixXd q, qd, qdd, tau;  ///< J x M
  /// J x M third derivative [rad/s^3 | m/s^3] where the samples come from a spline (no
  /// columns from samplesWithDynamics()).
  Eigen::MatrixXd jerk;
  /// Per joint j: 6 x M, column m = W_j(t_m) = (f [N], m [N m]) in j's pre-motion frame.
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> wrench;
  int numPoints() const { return static_cast<int>(t.size()); }
};

/// Evaluates `trajectory` and the inverse dynamics of `model` at `points` >= 2 uniform times
/// in [0, t_f]. Throws pemo::InputError if the trajectory's joint count differs from the model's.
SolutionSamples sampleSolution(const multibody::Model& model,
                               const spline::JointTrajectory& trajectory, int points);

/// The same at the given times `t` [s] in [0, t_f], any grid (e.g. a controller's rate).
SolutionSamples sampleSolutionAt(const multibody::Model& model,
                                 const spline::JointTrajectory& trajectory,
                                 const Eigen::VectorXd& t);

/// The inverse dynamics of `model` along given motion: q, qd, qdd are J x M at the M times
/// `t` [s] (any grid). Throws pemo::InputError on mismatched sizes.
SolutionSamples samplesWithDynamics(const multibody::Model& model, Eigen::VectorXd t,
                                    Eigen::MatrixXd q, Eigen::MatrixXd qd, Eigen::MatrixXd qdd);

}  // namespace pemo::tasks
