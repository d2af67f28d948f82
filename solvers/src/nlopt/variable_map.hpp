#pragma once

#include <Eigen/Core>

#include "pemo/solvers/evaluator.hpp"

namespace pemo::solvers::detail {

/// The variables an NLopt run sees: x = origin + T y, y = 0 at the run's start. SLSQP starts
/// its BFGS matrix from the identity, i.e. it assumes the Lagrangian's curvature is the same in
/// every direction of the variables it is given. With T = V |Λ|^(-1/2) from the eigenvectors V
/// and eigenvalues Λ of the Lagrangian Hessian H at the start (made positive definite: absolute
/// values, floored at kFloor times the largest), T'HT = I there, so the first step is a Newton
/// step and BFGS only has to follow the change of H. Eigen-directions where H vanishes (to
/// rounding) keep a unit scale, the problem's own metric. Without curvature (no Hessian, or
/// H = 0 as for a time-optimal cost before any row is active) the map is the identity.
class VariableMap {
 public:
  explicit VariableMap(int n);

  /// T from the Lagrangian Hessian at x (objective factor 1, multipliers lambda of size m, or
  /// none when empty); the identity when the evaluator has no Hessian or H vanishes. False when
  /// the Hessian could not be evaluated (stopReason() says why).
  bool build(Evaluator& evaluator, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda);

  /// Makes the map the identity.
  void reset() { identity_ = true; }
  bool identity() const { return identity_; }
  const Eigen::MatrixXd& matrix() const { return T_; }

  /// x = origin + T y.
  void toX(const double* y, Eigen::VectorXd& x) const;
  /// y of x (inverse map; exact for the identity).
  void toY(const Eigen::VectorXd& x, double* y) const;
  /// Tᵀ g: a gradient in x to one in y.
  void gradientToY(const Eigen::VectorXd& gx, double* gy) const;

 private:
  int n_;
  bool identity_ = true;
  Eigen::VectorXd origin_;
  Eigen::MatrixXd T_, inverse_;
  Eigen::VectorXd hessian_;
};

}  // namespace pemo::solvers::detail
