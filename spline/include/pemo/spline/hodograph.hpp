#pragma once

#include <Eigen/SparseCore>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/spline/bspline_basis.hpp"

namespace pemo::spline {

/// The r-th derivative (with respect to τ) of a spline in `basis` is itself a spline of degree
/// p − r with n − r control points c = map · d (per joint; for all joints C = D mapᵀ) on the
/// knots with r removed at each end. B-splines are non-negative and sum to one, so the curve
/// lies in the convex hull of its control points: min c ≤ d^r q/dτ^r ≤ max c on all of [0, 1],
/// between samples too. In time, divide by t_f^r.
struct Hodograph {
  int order = 0;
  /// Basis of the derivative curve (degree p − order, n − order functions).
  BSplineBasis basis;
  /// (n − order) x n, at most order + 1 nonzeros per row.
  Eigen::SparseMatrix<double, Eigen::RowMajor> map;
};

/// Hodograph of order 1 (q̇: (n−1) x n), 2 (q̈: (n−2) x n) or 3 (jerk: (n−3) x n). Throws
/// InputError if order is not 1 to kMaxDerivativeOrder, order > p, or an interior knot repeats more
/// than p − order + 1 times (the lower derivative would jump there, so this one has no spline
/// form).
Hodograph derivativeControlPoints(const BSplineBasis& basis, int order = 1);

}  // namespace pemo::spline
