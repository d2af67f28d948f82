#include "pose_error.hpp"

#include <cmath>

namespace pemo::tasks::detail {
namespace {

// 1/2 vee(A - Aᵀ).
Eigen::Vector3d skewPart(const Eigen::Matrix3d& a) {
  return 0.5 * Eigen::Vector3d(a(2, 1) - a(1, 2), a(0, 2) - a(2, 0), a(1, 0) - a(0, 1));
}

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return m;
}

}  // namespace

int poseResidualSize(const PoseTarget& target) {
  return target.hasOrientation ? 6 : 3;
}

multibody::BodyFrame linkPointFrame(const multibody::Model& model, const std::string& link,
                                    const Eigen::Vector3d& point) {
  multibody::BodyFrame frame = model.linkFrame(link);
  frame.placement = frame.placement * Eigen::Translation3d(point);
  return frame;
}

multibody::BodyFrame targetFrame(const multibody::Model& model, const PoseTarget& target) {
  return linkPointFrame(model, target.link, target.point);
}

void poseResidual(const PoseTarget& target, const Eigen::Isometry3d& pose,
                  Eigen::Ref<Eigen::VectorXd> r) {
  r.head<3>() = pose.translation() - target.position;
  if (target.hasOrientation) r.tail<3>() = skewPart(target.rotation.transpose() * pose.linear());
}

// With dR/dq_k = [w_k]x R (w_k the angular Jacobian column), dr/dq_k = 1/2 vee(A - Aᵀ) for
// A = R*ᵀ [w_k]x R.
void poseResidualJacobian(const PoseTarget& target, const multibody::FrameKinematics& kin,
                          Eigen::Ref<Eigen::MatrixXd> G) {
  G.topRows<3>() = kin.jacobian.topRows<3>();
  if (!target.hasOrientation) return;
  const Eigen::Matrix3d& R = kin.pose.linear();
  for (Eigen::Index k = 0; k < kin.jacobian.cols(); ++k)
    G.block<3, 1>(3, k) =
        skewPart(target.rotation.transpose() * hat(kin.jacobian.col(k).tail<3>()) * R);
}

// d^2R/dq_j dq_l = [w_j]x [w_l]x R for j at or above l on the path (w_j fixed by q_l then,
// and q_j turns w_l and R together).
void addPoseResidualHessian(const multibody::Model& model, const PoseTarget& target,
                            const multibody::FrameKinematics& kin, const Eigen::VectorXd& w,
                            Eigen::Ref<Eigen::MatrixXd> H, Eigen::Ref<Eigen::MatrixXd> scratch) {
  multibody::computeFramePositionHessian(model, kin, w.head<3>(), scratch);
  H += scratch;
  if (!target.hasOrientation) return;
  const Eigen::Matrix3d& R = kin.pose.linear();
  const Eigen::Vector3d mu = w.tail<3>();
  for (std::size_t a = 0; a < kin.path.size(); ++a) {
    const int j = kin.path[a];
    const Eigen::Matrix3d wj = hat(kin.jacobian.col(j).tail<3>());
    for (std::size_t b = a; b < kin.path.size(); ++b) {
      const int l = kin.path[b];
      const Eigen::Matrix3d second = wj * hat(kin.jacobian.col(l).tail<3>()) * R;
      const double value = mu.dot(skewPart(target.rotation.transpose() * second));
      H(j, l) += value;
      if (l != j) H(l, j) += value;
    }
  }
}

double poseResidualBound(const PoseTarget& target, int row) {
  return row < 3 ? target.positionTolerance : std::sin(target.orientationTolerance);
}

}  // namespace pemo::tasks::detail
