#include "pemo/multibody/kinematics.hpp"

#include "check.hpp"
#include "joint_motion.hpp"

namespace pemo::multibody {

void computeForwardKinematics(const Model& model, Data& data,
                              const Eigen::Ref<const Eigen::VectorXd>& q) {
  detail::checkData(model, data, "computeForwardKinematics");
  detail::checkVector(model, q, "q", "computeForwardKinematics");
  for (int n = 0; n < model.nq(); ++n) detail::updateFramePose(model, data, n, q[n]);
}

}  // namespace pemo::multibody
