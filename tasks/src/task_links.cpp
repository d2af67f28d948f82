#include "pemo/tasks/task_links.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

#include "pemo/core/error.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/frame_kinematics.hpp"
#include "pose_error.hpp"

namespace pemo::tasks {

std::vector<TaskLink> taskLinks(const multibody::Model& model, const TaskSpec& spec) {
  std::vector<TaskLink> links;
  if (spec.hasGoalPose)
    links.push_back(
        {spec.goalPose.link, detail::targetFrame(model, spec.goalPose), spec.goalPose.point});
  const auto add = [&](const std::string& link, const Eigen::Vector3d& point) {
    const bool listed =
        std::any_of(links.begin(), links.end(), [&](const TaskLink& l) { return l.name == link; });
    if (!listed) links.push_back({link, detail::linkPointFrame(model, link, point), point});
  };
  if (spec.hasStartPose) add(spec.startPose.link, spec.startPose.point);
  for (const WorkspaceBound& bound : spec.workspace) add(bound.link, bound.point);
  for (const ViaPoint& via : spec.viaPoints)
    if (!via.isJoints()) add(via.pose.link, via.pose.point);
  return links;
}

Eigen::Matrix3Xd linkPositions(const multibody::Model& model, const TaskLink& link,
                               const Eigen::MatrixXd& q) {
  multibody::Data data(model);
  multibody::FrameKinematics kin(model);
  Eigen::Matrix3Xd out(3, q.cols());
  for (Eigen::Index m = 0; m < q.cols(); ++m) {
    multibody::computeFrameJacobian(model, data, link.frame, q.col(m), kin);
    out.col(m) = kin.pose.translation();
  }
  return out;
}

PoseError goalPoseError(const multibody::Model& model, const TaskSpec& spec,
                        const Eigen::VectorXd& qf) {
  return spec.hasGoalPose ? poseError(model, spec.goalPose, qf) : PoseError{};
}

PoseError poseError(const multibody::Model& model, const PoseTarget& target,
                    const Eigen::VectorXd& q) {
  PoseError error;
  multibody::Data data(model);
  multibody::FrameKinematics kin(model);
  multibody::computeFrameJacobian(model, data, detail::targetFrame(model, target), q, kin);
  error.position = (kin.pose.translation() - target.position).norm();
  if (target.hasOrientation)
    error.orientation = Eigen::AngleAxisd(target.rotation.transpose() * kin.pose.linear()).angle();
  return error;
}

std::vector<ViaError> viaPointErrors(const multibody::Model& model, const TaskSpec& spec,
                                     const spline::JointTrajectory& trajectory,
                                     const Eigen::VectorXd& times) {
  if (times.size() != static_cast<Eigen::Index>(spec.viaPoints.size()))
    throw InputError("viaPointErrors: " + std::to_string(times.size()) + " times for " +
                     std::to_string(spec.viaPoints.size()) + " via points");
  std::vector<ViaError> errors;
  for (std::size_t v = 0; v < spec.viaPoints.size(); ++v) {
    const ViaPoint& via = spec.viaPoints[v];
    const Eigen::VectorXd q =
        trajectory.position(times[static_cast<Eigen::Index>(v)] * trajectory.finalTime());
    ViaError error;
    if (via.isJoints()) {
      for (Eigen::Index i = 0; i < q.size(); ++i)
        if (!std::isnan(via.q[i])) error.joints = std::max(error.joints, std::abs(q[i] - via.q[i]));
    } else {
      error.pose = poseError(model, via.pose, q);
    }
    errors.push_back(error);
  }
  return errors;
}

}  // namespace pemo::tasks
