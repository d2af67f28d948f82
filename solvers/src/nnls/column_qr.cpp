#include "column_qr.hpp"

#include <Eigen/Householder>
#include <Eigen/Jacobi>

namespace pemo::solvers::detail {

void ColumnQr::reset(const Eigen::VectorXd& b) {
  const Eigen::Index n = b.size();
  q_.setIdentity(n, n);
  r_.setZero(n, n);
  qtb_ = b;
  v_.resize(n);
  workspace_.resize(n);
  p_ = 0;
}

bool ColumnQr::append(const Eigen::Ref<const Eigen::VectorXd>& a, double dependent) {
  const Eigen::Index n = q_.rows();
  if (p_ == n) return false;
  v_.noalias() = q_.transpose() * a;
  const Eigen::Index tail = n - p_;
  if (v_.tail(tail).norm() <= dependent) return false;
  // One reflection H of rows p..n-1 takes Qᵀa to (R column, 0); Q becomes Q H, Qᵀb becomes H Qᵀb.
  double tau = 0.0, beta = 0.0;
  v_.tail(tail).makeHouseholderInPlace(tau, beta);
  const auto essential = v_.tail(tail - 1);
  q_.rightCols(tail).applyHouseholderOnTheRight(essential, tau, workspace_.data());
  qtb_.tail(tail).applyHouseholderOnTheLeft(essential, tau, workspace_.data());
  r_.col(p_).head(p_) = v_.head(p_);
  r_(p_, p_) = beta;
  ++p_;
  return true;
}

void ColumnQr::remove(int j) {
  // Shifting the later columns left leaves R upper Hessenberg from column j on; one rotation
  // of rows (c, c+1) per column restores the triangle.
  for (int c = j; c + 1 < p_; ++c) r_.col(c).head(c + 2) = r_.col(c + 1).head(c + 2);
  for (int c = j; c + 1 < p_; ++c) {
    Eigen::JacobiRotation<double> g;
    g.makeGivens(r_(c, c), r_(c + 1, c));
    r_.middleCols(c, p_ - 1 - c).applyOnTheLeft(c, c + 1, g.adjoint());
    r_(c + 1, c) = 0.0;
    qtb_.applyOnTheLeft(c, c + 1, g.adjoint());
    q_.applyOnTheRight(c, c + 1, g);
  }
  --p_;
  r_.col(p_).setZero();
}

void ColumnQr::solve(Eigen::Ref<Eigen::VectorXd> y) const {
  y = r_.topLeftCorner(p_, p_).triangularView<Eigen::Upper>().solve(qtb_.head(p_));
}

}  // namespace pemo::solvers::detail
