#pragma once

#include <vector>

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"

namespace pemo::solvers {

/// One structurally nonzero entry of a sparse matrix (0-based row and column).
struct SparseEntry {
  int row = 0;
  int col = 0;
};

/// A smooth nonlinear program
///
///     minimize f(x)  subject to  xLower <= x <= xUpper,  cLower <= c(x) <= cUpper,
///
/// with x in R^n and c(x) in R^m. A row with cLower == cUpper is an equality; bounds may be
/// +-infinity (std::numeric_limits<double>::infinity()). The Jacobian dc/dx has a fixed sparsity
/// structure (jacobianStructure()) whose values evalDerivatives() writes in the same order.
///
/// Backends never call the evaluation hooks directly: pemo::solvers::Evaluator does, caches the
/// results per x, counts the calls and checks every output for NaN/Inf. Because the values and the
/// derivatives of a problem often come from one pass (e.g. one dynamics recursion), the two hooks
/// are independent: evalDerivatives() may be called at an x where evalValues() never was, and
/// vice versa. An implementation may cache internally, but must not rely on a call order.
///
/// Evaluation hooks may throw; the exception is carried through the backend and rethrown by
/// Solver::solve().
class NlpProblem {
 public:
  virtual ~NlpProblem() = default;

  /// n, the number of variables.
  virtual int numVariables() const = 0;
  /// m, the number of constraint rows (may be 0).
  virtual int numConstraints() const = 0;

  /// Variable bounds, each of size n; lower[i] <= upper[i]; +-infinity for none.
  virtual Eigen::VectorXd variableLower() const = 0;
  virtual Eigen::VectorXd variableUpper() const = 0;
  /// Constraint bounds, each of size m; equal entries make an equality row.
  virtual Eigen::VectorXd constraintLower() const = 0;
  virtual Eigen::VectorXd constraintUpper() const = 0;
  /// Starting point, size n, finite.
  virtual Eigen::VectorXd initialGuess() const = 0;

  /// Nonzeros of the m x n constraint Jacobian; no duplicates, indices in range. Fixed for the
  /// lifetime of the problem; evalDerivatives() writes jacValues in exactly this order.
  virtual std::vector<SparseEntry> jacobianStructure() const = 0;

  /// Objective f(x) and constraints c(x) (size m) at x (size n).
  virtual void evalValues(const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) = 0;

  /// Gradient of f (size n) and the Jacobian values (size nnz, in jacobianStructure() order).
  virtual void evalDerivatives(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> grad,
                               Eigen::Ref<Eigen::VectorXd> jacValues) = 0;

  /// True when evalHessian() is implemented; backends that can use it (Ipopt) then do.
  virtual bool hasHessian() const { return false; }

  /// Nonzeros of the LOWER triangle (row >= col) of the n x n Lagrangian Hessian.
  virtual std::vector<SparseEntry> hessianStructure() const { return {}; }

  /// Values of the lower triangle of  objFactor * d2f/dx2 + sum_i lambda_i * d2c_i/dx2
  /// (lambda of size m), in hessianStructure() order. Only called when hasHessian().
  virtual void evalHessian(const Eigen::VectorXd& x, double objFactor,
                           const Eigen::VectorXd& lambda, Eigen::Ref<Eigen::VectorXd> values) {
    (void)x;
    (void)objFactor;
    (void)lambda;
    (void)values;
  }
};

}  // namespace pemo::solvers
