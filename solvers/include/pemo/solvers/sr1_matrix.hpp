#pragma once

/// @file sr1_matrix.hpp
/// One element of a partitioned quasi-Newton Hessian (Griewank and Toint; the default element
/// update of LANCELOT): a small dense symmetric-rank-one approximation.

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"

namespace pemo::solvers {

/// B ≈ ∇²φ for one element function φ of n variables, by symmetric rank-one updates. SR1 rather
/// than BFGS because elements are often indefinite (a constraint term times a multiplier of
/// either sign) while their sum is not: BFGS must bend each element positive, and then the
/// flat directions of the sum, where the elements cancel, come out far too stiff. B starts at
/// zero (no curvature known), so an element whose gradient never changes adds nothing.
/// update() allocates nothing.
class Sr1Matrix {
 public:
  explicit Sr1Matrix(int n = 0);

  /// s: step of the element's variables, y: change of its gradient over that step (size n).
  /// B += r rᵀ / (rᵀs) with r = y − Bs, so that afterwards B s = y. Skipped (returns false)
  /// when s = 0, when B already maps s to y (|r| <= 1e-12 |y|), or when |rᵀs| <= 1e-8 |r| |s|,
  /// where the update would be unbounded.
  bool update(const Eigen::Ref<const Eigen::VectorXd>& s,
              const Eigen::Ref<const Eigen::VectorXd>& y);

  /// The current approximation, n x n, symmetric (possibly indefinite).
  const Eigen::MatrixXd& matrix() const { return B_; }
  /// False until the first update was applied: B is still zero.
  bool started() const { return started_; }

 private:
  Eigen::MatrixXd B_;
  Eigen::VectorXd r_;
  bool started_ = false;
};

}  // namespace pemo::solvers
