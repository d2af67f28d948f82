#include "pose_error.hpp"

#include <cmath>
#include <limits>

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
  return target.hasOrientation ? 7 : 3;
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
  if (!target.hasOrientation) return;
  const Eigen::Matrix3d a = target.rotation.transpose() * pose.linear();
  r.segment<3>(3) = skewPart(a);
  r[6] = 0.5 * (a.trace() - 1.0);
}

// With dR/dq_k = [w_k]x R (w_k the angular Jacobian column), the rotation rows' derivative is
// 1/2 vee(A - Aᵀ) for A = R*ᵀ [w_k]x R, and the cosine's 1/2 tr A = -w_k · 1/2 vee(B - Bᵀ) for
// B = R R*ᵀ (tr([w]x M) = -2 w · 1/2 vee(M - Mᵀ)).
void poseResidualJacobian(const PoseTarget& target, const multibody::FrameKinematics& kin,
                          Eigen::Ref<Eigen::MatrixXd> G) {
  G.topRows<3>() = kin.jacobian.topRows<3>();
  if (!target.hasOrientation) return;
  const Eigen::Matrix3d& R = kin.pose.linear();
  const Eigen::Vector3d error = skewPart(R * target.rotation.transpose());
  for (Eigen::Index k = 0; k < kin.jacobian.cols(); ++k) {
    const Eigen::Vector3d w = kin.jacobian.col(k).tail<3>();
    G.block<3, 1>(3, k) = skewPart(target.rotation.transpose() * hat(w) * R);
    G(6, k) = -w.dot(error);
  }
}

// d^2R/dq_j dq_l = [w_j]x [w_l]x R for j at or above l on the path (w_j fixed by q_l then,
// and q_j turns w_l and R together); the rotation rows take the skew part of R*ᵀ times it, the
// cosine row half its trace.
void addPoseResidualHessian(const multibody::Model& model, const PoseTarget& target,
                            const multibody::FrameKinematics& kin, const Eigen::VectorXd& w,
                            Eigen::Ref<Eigen::MatrixXd> H, Eigen::Ref<Eigen::MatrixXd> scratch) {
  multibody::computeFramePositionHessian(model, kin, w.head<3>(), scratch);
  H += scratch;
  if (!target.hasOrientation) return;
  const Eigen::Matrix3d& R = kin.pose.linear();
  const Eigen::Vector3d mu = w.segment<3>(3);
  const double nu = w[6];
  for (std::size_t a = 0; a < kin.path.size(); ++a) {
    const int j = kin.path[a];
    const Eigen::Matrix3d wj = hat(kin.jacobian.col(j).tail<3>());
    for (std::size_t b = a; b < kin.path.size(); ++b) {
      const int l = kin.path[b];
      const Eigen::Matrix3d second =
          target.rotation.transpose() * wj * hat(kin.jacobian.col(l).tail<3>()) * R;
      const double value = mu.dot(skewPart(second)) + 0.5 * nu * second.trace();
      H(j, l) += value;
      if (l != j) H(l, j) += value;
    }
  }
}

RowBounds poseResidualBounds(const PoseTarget& target, int row) {
  if (row < 3) return {-target.positionTolerance, target.positionTolerance};
  if (row < 6) {
    const double bound = std::sin(target.orientationTolerance);
    return {-bound, bound};
  }
  return {0.0, std::numeric_limits<double>::infinity()};
}

}  // namespace pemo::tasks::detail
