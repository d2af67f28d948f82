#pragma once

#include <vector>

#include <Eigen/Core>

namespace pemo::solvers::detail {

/// argmin_y |A y - b|² + μ² |y|² subject to y_k >= 0 for every column k with free[k] == 0, the
/// columns scaled to unit length inside (μ is in those units, dimensionless). Unlike the plain
/// fit, which has a whole polytope of minimizers when the columns outnumber the rows, this is
/// strictly convex: the answer is unique and moves by O(|δb| / μ²) when b moves by δb, so
/// roundoff cannot pick another one. A column of zeros gets 0. Requires mu > 0.
Eigen::VectorXd regularizedSignConstrainedLeastSquares(const Eigen::MatrixXd& A,
                                                       const Eigen::VectorXd& b,
                                                       const std::vector<char>& free, double mu);

}  // namespace pemo::solvers::detail
