#pragma once
/// @file task_links.hpp
/// The links a task names (its poses, workspace bounds and via points): their paths for
/// trajectory.csv and the figures, and the pose error a solution leaves at t_f.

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
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< [m] the point, in the link frame
};

/// The goal pose's link point, then the start pose's, the workspace bounds' and via points'
/// points of links not yet listed (one point per link name).
std::vector<TaskLink> taskLinks(const multibody::Model& model, const TaskSpec& spec);

/// Root-frame positions [m] (3 x M) of @p link at the columns of @p q (N x M).
Eigen::Matrix3Xd linkPositions(const multibody::Model& model, const TaskLink& link,
                               const Eigen::MatrixXd& q);

/// How far joint values leave a pose target.
struct PoseError {
  double position = 0.0;     ///< [m] |p - p*|
  double orientation = 0.0;  ///< [rad] angle of R*ᵀ R; 0 without an orientation target
};

/// How far @p target's link point is from its pose at joint values @p q.
PoseError poseError(const multibody::Model& model, const PoseTarget& target,
                    const Eigen::VectorXd& q);

/// The pose error at @p qf; zeros without a goal pose.
PoseError goalPoseError(const multibody::Model& model, const TaskSpec& spec,
                        const Eigen::VectorXd& qf);

/// How far a trajectory leaves one via point at its time.
struct ViaError {
  PoseError pose;       ///< of a link pose (zeros for joint values)
  double joints = 0.0;  ///< [rad | m] largest |q_i(τ) - q_i| of a joint via point's joints
};

/// The error of every via point of @p spec on @p trajectory at its normalized time in @p times
/// (spec order; TaskResult::viaTimes).
std::vector<ViaError> viaPointErrors(const multibody::Model& model, const TaskSpec& spec,
                                     const spline::JointTrajectory& trajectory,
                                     const Eigen::VectorXd& times);

}  // namespace pemo::tasks
