#pragma once

#include <vector>

#include <Eigen/Core>

namespace pemo::solvers::detail {

/// argmin_y |A y - b|_2 subject to y_k >= 0 for every column k with free[k] == 0 (Lawson and
/// Hanson's active-set method, free columns always in the passive set). Columns are scaled to
/// unit length inside; dependent columns get the minimum-norm split. A column of zeros gets 0.
Eigen::VectorXd signConstrainedLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                            const std::vector<char>& free);

}  // namespace pemo::solvers::detail
