#include "cost_links.hpp"

namespace pemo::tasks::detail {
namespace {

constexpr int kRows = PEMO_COST_LINK_SIZE;

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d s;
  s << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return s;
}

}  // namespace

CostLinks::CostLinks(const multibody::Model& model, const CostInstance& cost)
    : model_(model), data_(model), kin_(model), second_(model) {
  for (const auto& request : cost.links()) {
    multibody::BodyFrame frame = model.linkFrame(request.name);
    frame.placement = frame.placement * Eigen::Translation3d(request.offset);
    frames_.push_back(frame);
  }
}

void CostLinks::store(int k, LinkMatrix& out) const {
  auto c = out.col(k);
  c.segment<3>(PEMO_COST_LINK_POSITION) = kin_.pose.translation();
  const Eigen::Matrix3d& r = kin_.pose.linear();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) c[PEMO_COST_LINK_ROTATION + 3 * a + b] = r(a, b);
  c.segment<6>(PEMO_COST_LINK_VELOCITY) = kin_.velocity;
  c.segment<6>(PEMO_COST_LINK_ACCELERATION) = kin_.acceleration;
}

void CostLinks::storeJacobian(Eigen::Ref<Eigen::MatrixXd> block) const {
  const int n = model_.nq();
  block.setZero();
  const auto& J = kin_.jacobian;
  block.block(PEMO_COST_LINK_POSITION, 0, 3, n) = J.topRows<3>();
  // Moving q_j turns the link about joint j's axis ω_j = J's angular column: dR/dq_j = [ω_j]× R.
  const Eigen::Matrix3d& r = kin_.pose.linear();
  for (int j = 0; j < n; ++j) {
    const Eigen::Matrix3d dr = skew(J.col(j).tail<3>()) * r;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) block(PEMO_COST_LINK_ROTATION + 3 * a + b, j) = dr(a, b);
  }
  block.block(PEMO_COST_LINK_VELOCITY, 0, 6, n) = kin_.dvelocity_dq;
  block.block(PEMO_COST_LINK_VELOCITY, n, 6, n) = J;
  block.block(PEMO_COST_LINK_ACCELERATION, 0, 6, n) = kin_.dacceleration_dq;
  block.block(PEMO_COST_LINK_ACCELERATION, n, 6, n) = kin_.dacceleration_dqd;
  block.block(PEMO_COST_LINK_ACCELERATION, 2 * n, 6, n) = J;
}

void CostLinks::evaluate(const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& qd,
                         const Eigen::Ref<const Eigen::VectorXd>& qdd, LinkMatrix& out) {
  for (int k = 0; k < size(); ++k) {
    multibody::computeFrameKinematics(model_, data_, frames_[static_cast<std::size_t>(k)], q, qd,
                                      qdd, kin_);
    store(k, out);
  }
}

void CostLinks::differentiate(const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& qd,
                              const Eigen::Ref<const Eigen::VectorXd>& qdd, LinkMatrix& out,
                              Eigen::Ref<Eigen::MatrixXd> jacobian) {
  for (int k = 0; k < size(); ++k) {
    multibody::computeFrameKinematicsDerivatives(
        model_, data_, frames_[static_cast<std::size_t>(k)], q, qd, qdd, kin_);
    store(k, out);
    storeJacobian(jacobian.middleRows(kRows * k, kRows));
  }
}

void CostLinks::addCurvature(const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& qd,
                             const Eigen::Ref<const Eigen::VectorXd>& qdd,
                             const Eigen::Ref<const Eigen::VectorXd>& weight,
                             Eigen::Ref<Eigen::MatrixXd> hessian) {
  for (int k = 0; k < size(); ++k) {
    const auto w = weight.segment(kRows * k, kRows);
    if (w.isZero(0.0)) continue;  // the cost does not read this link here
    multibody::computeFrameJacobian(model_, data_, frames_[static_cast<std::size_t>(k)], q, kin_);
    multibody::FrameWeight fw;
    fw.position = w.segment<3>(PEMO_COST_LINK_POSITION);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) fw.rotation(a, b) = w[PEMO_COST_LINK_ROTATION + 3 * a + b];
    fw.velocity = w.segment<6>(PEMO_COST_LINK_VELOCITY);
    fw.acceleration = w.segment<6>(PEMO_COST_LINK_ACCELERATION);
    multibody::computeFrameSecondDerivatives(model_, kin_, qd, qdd, fw, second_);
    hessian += second_.hessian;
  }
}

}  // namespace pemo::tasks::detail
