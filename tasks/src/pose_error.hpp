#pragma once
// The residual of a link pose against a PoseTarget and its exact first and second derivatives
// in q: the goal-pose rows of the NLP, the inverse kinematics that starts them and the pose
// error a summary reports all use this one definition.

#include <Eigen/Core>

#include <string>

#include "pemo/multibody/frame_kinematics.hpp"
#include "pemo/multibody/model.hpp"
#include "pemo/tasks/task_spec.hpp"

namespace pemo::tasks::detail {

/// 3 (position) or 7 (and orientation) residual entries.
int poseResidualSize(const PoseTarget& target);
/// @p point [m] of @p link (in its frame) as a frame on the link's body.
/// @throws InputError for an unknown link.
multibody::BodyFrame linkPointFrame(const multibody::Model& model, const std::string& link,
                                    const Eigen::Vector3d& point);
/// The target's point as a frame on its link's body. @throws InputError for an unknown link.
multibody::BodyFrame targetFrame(const multibody::Model& model, const PoseTarget& target);
/// r = (p - p*, 1/2 vee(A - Aᵀ), (tr A - 1)/2) with A = R*ᵀR: position error [m], then
/// sin(angle) axis of the rotation error resolved in the target frame and cos(angle), without
/// which an angle of pi would pass for 0.
void poseResidual(const PoseTarget& target, const Eigen::Isometry3d& pose,
                  Eigen::Ref<Eigen::VectorXd> r);
/// dr/dq (size x N) from the frame's pose and Jacobian.
void poseResidualJacobian(const PoseTarget& target, const multibody::FrameKinematics& kin,
                          Eigen::Ref<Eigen::MatrixXd> G);
/// Adds sum_i w_i d^2 r_i / dq dq (N x N) to H; `scratch` is N x N.
void addPoseResidualHessian(const multibody::Model& model, const PoseTarget& target,
                            const multibody::FrameKinematics& kin, const Eigen::VectorXd& w,
                            Eigen::Ref<Eigen::MatrixXd> H, Eigen::Ref<Eigen::MatrixXd> scratch);
struct RowBounds {
  double lower, upper;
};
/// Bounds of residual entry @p row: +-tolerance [m], +-sin(orientation tolerance), and
/// cos(angle) >= 0 (angle <= pi/2: never active within an orientation tolerance below pi/2).
RowBounds poseResidualBounds(const PoseTarget& target, int row);

}  // namespace pemo::tasks::detail
