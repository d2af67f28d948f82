#include "pemo/tasks/cost_plugin_model.hpp"

#include "pemo/tasks/task_spec.hpp"

namespace pemo::tasks {

CostModelInfo costModelInfo(const multibody::Model& model, const LimitSet* limits) {
  CostModelInfo info;
  const auto n = static_cast<Eigen::Index>(model.joints.size());
  info.positionLower.resize(n);
  info.positionUpper.resize(n);
  info.velocity.resize(n);
  info.effort.resize(n);
  info.gravity = model.gravity;
  // Parents come before children, so one pass composes every chain. At q = 0 a joint's motion
  // has no rotation (revolute by angle 0, prismatic never), so the subsystem frame of a parent
  // is oriented like its pre-motion frame.
  for (const auto& joint : model.joints) {
    info.jointNames.push_back(joint.name);
    const Eigen::Matrix3d local = joint.origin.linear();
    info.jointRotation.push_back(joint.parent < 0 ? local
                                                  : info.jointRotation[joint.parent] * local);
    info.jointFrameFixed.push_back(joint.parent < 0);
  }
  for (const auto& link : model.links) info.linkNames.push_back(link.name);
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto& l = model.joints[static_cast<std::size_t>(j)].limits;
    info.positionLower[j] = limits ? limits->lower[j] : l.lower;
    info.positionUpper[j] = limits ? limits->upper[j] : l.upper;
    info.velocity[j] = limits ? limits->velocity[j] : l.velocity;
    info.effort[j] = limits ? limits->effort[j] : l.effort;
  }
  return info;
}

}  // namespace pemo::tasks
