#include "pemo/tasks/cost_plugin_model.hpp"

namespace pemo::tasks {

CostModelInfo costModelInfo(const multibody::Model& model) {
  CostModelInfo info;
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
  return info;
}

}  // namespace pemo::tasks
