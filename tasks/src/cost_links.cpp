#include "cost_links.hpp"

#include <algorithm>
#include <cmath>

namespace pemo::tasks::detail {
namespace {

// As cost_curvature.cpp: central differences of an exact first derivative in q, error O(h²)
// times the kinematics' third derivative plus rounding of eps |∂ζ| / h.
constexpr double kRelativeStep = 1e-5;

constexpr int kRows = PEMO_COST_LINK_SIZE;

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d s;
  s << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return s;
}

}  // namespace

CostLinks::CostLinks(const multibody::Model& model, const CostInstance& cost)
    : model_(model), data_(model), kin_(model) {
  for (const auto& request : cost.links()) {
    multibody::BodyFrame frame = model.linkFrame(request.name);
    frame.placement = frame.placement * Eigen::Translation3d(request.offset);
    frames_.push_back(frame);
  }
  const int n = model.nq();
  y_.resize(3 * n);
  block_.resize(kRows, 3 * n);
  row_.resize(3 * n);
  plus_.resize(3 * n);
  base_.resize(n);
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

void CostLinks::weightedJacobian(int k, const Eigen::Ref<const Eigen::VectorXd>& weight) {
  const int n = model_.nq();
  multibody::computeFrameKinematicsDerivatives(model_, data_, frames_[static_cast<std::size_t>(k)],
                                               y_.head(n), y_.segment(n, n), y_.tail(n), kin_);
  storeJacobian(block_);
  row_.noalias() = block_.transpose() * weight;
}

void CostLinks::addCurvature(const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& qd,
                             const Eigen::Ref<const Eigen::VectorXd>& qdd,
                             const Eigen::Ref<const Eigen::VectorXd>& weight,
                             Eigen::Ref<Eigen::MatrixXd> hessian) {
  const int n = model_.nq();
  y_ << q, qd, qdd;
  for (int k = 0; k < size(); ++k) {
    const auto w = weight.segment(kRows * k, kRows);
    if (w.isZero(0.0)) continue;  // the cost does not read this link here
    // The rows of q by central differences in q; the rows of q̇ and q̈ follow by symmetry but
    // for the (q̇, q̇) block, where ζ is quadratic in q̇ (the acceleration's velocity-product
    // terms) and ∂ζ/∂q̇ linear: a one-sided difference of any step is exact there. ζ is linear in
    // q̈, so its (q̈, q̇) and (q̈, q̈) blocks are zero.
    for (int m = 0; m < n; ++m) {
      double& y = y_[m];
      const double y0 = y;
      const double h = kRelativeStep * std::max(1.0, std::abs(y0));
      y = y0 + h;
      weightedJacobian(k, w);
      plus_ = row_;
      y = y0 - h;
      weightedJacobian(k, w);
      y = y0;
      const double scale = 0.5 / h;
      for (int i = 0; i < 3 * n; ++i) {
        const double d = scale * (plus_[i] - row_[i]);
        // The (q, q) block is symmetric only to rounding: average it.
        const double share = i < n ? 0.5 : 1.0;
        hessian(i, m) += share * d;
        hessian(m, i) += share * d;
      }
    }
    weightedJacobian(k, w);
    base_ = row_.segment(n, n);
    for (int m = n; m < 2 * n; ++m) {
      double& y = y_[m];
      const double y0 = y;
      y = y0 + 1.0;
      weightedJacobian(k, w);
      y = y0;
      hessian.col(m).segment(n, n) += row_.segment(n, n) - base_;
    }
  }
}

}  // namespace pemo::tasks::detail
