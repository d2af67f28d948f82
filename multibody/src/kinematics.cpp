#include "pemo/multibody/kinematics.hpp"

#include "check.hpp"
#include "joint_motion.hpp"

namespace pemo::multibody {

void computeForwardKinematics(const Model& model, Data& data,
                              const Eigen::Ref<const Eigen::VectorXd>& q) {
  detail::checkData(model, data, "computeForwardKinematics");
  detail::checkVector(model, q, "q", "computeForwardKinematics");
  for (int n = 0; n < model.nq(); ++n) {
    const Joint& joint = model.joints[n];
    Eigen::Isometry3d& frame = data.jointFramePose[n];
    frame = joint.parent < 0 ? joint.origin : data.framePose[joint.parent] * joint.origin;
    Eigen::Isometry3d& pose = data.framePose[n];
    pose.linear().noalias() = frame.linear() * detail::motionRotation(joint, q[n]);
    pose.translation() =
        frame.translation() + frame.linear() * detail::motionTranslation(joint, q[n]);
  }
}

}  // namespace pemo::multibody
