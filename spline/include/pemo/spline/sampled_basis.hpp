#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/spline/bspline_basis.hpp"

namespace pemo::spline {

/// Sparse basis matrices on a fixed grid of normalized times, built once and reused for every
/// evaluation of every trajectory on that grid.
struct SampledBasis {
  using Matrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

  /// Sample times τ_k in [0, 1], K entries.
  Eigen::VectorXd taus;
  /// `N[k]` (K x n) holds d^k/dτ^k N_j(τ_row), k = 0..maxOrder. Each row has exactly p + 1
  /// stored entries, columns first(row)..first(row) + p, explicit zeros kept, so the sparsity
  /// pattern is the same for every order and never changes (fixed Jacobian structure).
  std::vector<Matrix> N;
  /// Column of the first stored entry of each row (span - p), K entries.
  Eigen::VectorXi first;
  int degree = 0;

  int numSamples() const { return static_cast<int>(taus.size()); }
  int maxOrder() const { return static_cast<int>(N.size()) - 1; }
};

/// Basis matrices of `basis` at `taus` for derivative orders 0..maxOrder (≤ 3), with respect to
/// τ (the caller scales order k by 1 / t_f^k). Throws InputError for τ outside [0, 1] or a bad
/// order.
SampledBasis sampleBasis(const BSplineBasis& basis, const Eigen::VectorXd& taus, int maxOrder = 2);

}  // namespace pemo::spline
