#include "variable_map.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace pemo::solvers::detail {

namespace {
// Eigenvalue magnitudes below this fraction of the largest are raised to it. Measured on the
// paper's joint_load (eigenvalues of the scaled objective's Hessian 5e-5 ... 1e3 at the guess),
// 1e-6 of the largest took 8 evaluations, a floor of 1e-3 (absolute) the same, 1e-2 17, 1e-1 31
// and 1 (what SLSQP assumes without a map, in these units) 75.
constexpr double kFloor = 1e-6;
// Eigenvalue magnitudes at or below this fraction of the largest are zero to the rounding of H
// (summed over the samples, then decomposed): H knows no curvature there, and those directions
// keep the problem's own metric, as the unscaled run has in every direction. Raised to the floor
// instead, they looked nearly free to SLSQP: a time-optimal Lagrangian (f = t_f, curvature only
// from its few active rows) vanishes on 72 of ur5's 97 directions, the motions of the joints no
// limit holds, and every run moved the arm along them, so each refinement round's torque peaks
// lay somewhere new (9 rounds, still violated); with their own metric the later rounds take
// 3-14 iterations and the peaks stay put.
constexpr double kZero = 1e-12;
}  // namespace

VariableMap::VariableMap(int n) : n_(n), origin_(Eigen::VectorXd::Zero(n)) {}

bool VariableMap::build(Evaluator& evaluator, const Eigen::VectorXd& x,
                        const Eigen::VectorXd& lambda) {
  identity_ = true;
  origin_.setZero();
  if (!evaluator.hasHessian()) return true;
  const Eigen::VectorXd weights = lambda.size() == evaluator.numConstraints()
                                      ? lambda
                                      : Eigen::VectorXd::Zero(evaluator.numConstraints());
  hessian_.resize(evaluator.hessianNonzeros());
  if (!evaluator.hessianValues(x.data(), 1.0, weights.data(), hessian_.data())) return false;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n_, n_);
  const auto& entries = evaluator.hessianStructure();
  for (std::size_t k = 0; k < entries.size(); ++k) {
    H(entries[k].row, entries[k].col) += hessian_[static_cast<Eigen::Index>(k)];
    if (entries[k].row != entries[k].col)
      H(entries[k].col, entries[k].row) += hessian_[static_cast<Eigen::Index>(k)];
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(H);
  if (eig.info() != Eigen::Success) return true;
  const Eigen::VectorXd magnitude = eig.eigenvalues().cwiseAbs();
  const double largest = magnitude.maxCoeff();
  if (!(largest > 0.0) || !std::isfinite(largest)) return true;
  Eigen::VectorXd scale = magnitude.cwiseMax(kFloor * largest).cwiseSqrt();
  for (Eigen::Index i = 0; i < n_; ++i)
    if (magnitude[i] <= kZero * largest) scale[i] = 1.0;
  T_ = eig.eigenvectors() * scale.cwiseInverse().asDiagonal();
  inverse_ = scale.asDiagonal() * eig.eigenvectors().transpose();
  origin_ = x;
  identity_ = false;
  return true;
}

void VariableMap::toX(const double* y, Eigen::VectorXd& x) const {
  const Eigen::Map<const Eigen::VectorXd> yv(y, n_);
  if (identity_)
    x = yv;
  else
    x.noalias() = origin_ + T_ * yv;
}

void VariableMap::toY(const Eigen::VectorXd& x, double* y) const {
  Eigen::Map<Eigen::VectorXd> yv(y, n_);
  if (identity_)
    yv = x;
  else
    yv.noalias() = inverse_ * (x - origin_);
}

void VariableMap::gradientToY(const Eigen::VectorXd& gx, double* gy) const {
  Eigen::Map<Eigen::VectorXd> out(gy, n_);
  if (identity_)
    out = gx;
  else
    out.noalias() = T_.transpose() * gx;
}

}  // namespace pemo::solvers::detail
