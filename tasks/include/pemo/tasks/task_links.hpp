#pragma once
/// @file task_links.hpp
/// The links a task names (its goal pose): their paths for trajectory.csv and the figures, and
/// the pose error a solution leaves at t_f.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/multibody/model.hpp"
#include "pemo/spline/joint_trajectory.hpp"
#include "pemo/tasks/task_spec.hpp"

namespace pemo::tasks {

/// A point on a link the task constrains, named for the link.
struct TaskLink {
  std::string name;  ///< the URDF link
  multibody::BodyFrame frame;
};

/// The goal pose's link point, then the workspace bounds' and via points' points of links not
/// yet listed (one point per link name).
std::vector<TaskLink> taskLinks(const multibody::Model& model, const TaskSpec& spec);

/// Root-frame positions [m] (3 x M) of @p link at the columns of @p q (N x M).
Eigen::Matrix3Xd linkPositions(const multibody::Model& model, const TaskLink& link,
                               const Eigen::MatrixXd& q);

/// How far a solution's q(t_f) leaves the goal pose.
struct PoseError {
  double position = 0.0;     ///< [m] |p - p*|
  double orientation = 0.0;  ///< [rad] angle of R*ᵀ R; 0 without an orientation target
};

/// The pose error at @p qf; zeros without a goal pose.
PoseError goalPoseError(const multibody::Model& model, const TaskSpec& spec,
                        const Eigen::VectorXd& qf);

/// [m] |p - p*| of every via point of @p spec on @p trajectory at its time.
std::vector<double> viaPointErrors(const multibody::Model& model, const TaskSpec& spec,
                                   const spline::JointTrajectory& trajectory);

}  // namespace pemo::tasks
