#pragma once
// Inverse kinematics for a PoseTarget inside the joint limits: the joint goal that the initial
// guess of a pose-goal task ends at.

#include <Eigen/Core>

#include "pemo/multibody/model.hpp"
#include "pemo/tasks/task_spec.hpp"

namespace pemo::tasks::detail {

struct IkResult {
  Eigen::VectorXd q;              ///< best joint values found, within [lower, upper]
  double positionError = 0.0;     ///< [m] |p - p*| there
  double orientationError = 0.0;  ///< [rad] rotation angle between R and R*, 0 without one
  bool reached = false;           ///< the residual is within the target's tolerances
};

/// Damped least squares (Levenberg-Marquardt) on the pose residual with its exact Jacobian,
/// steps projected onto the limits, from @p guess and then from a fixed set of points inside
/// the limits until one reaches the target. Infinite limits are taken as [-pi, pi].
IkResult solveInverseKinematics(const multibody::Model& model, const PoseTarget& target,
                                const Eigen::VectorXd& guess, const Eigen::VectorXd& lower,
                                const Eigen::VectorXd& upper);

}  // namespace pemo::tasks::detail
