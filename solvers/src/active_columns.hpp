#pragma once

#include <vector>

#include <Eigen/Core>

#include "pemo/solvers/optimality.hpp"

namespace pemo::solvers::detail {

/// The least-squares view of stationarity ∇f + Jᵀλ + z = 0 at a point: one column per row or
/// variable bound within `active` of a bound, +J_jᵀ (λ_j = y >= 0) near an upper bound, -J_jᵀ
/// (λ_j = -y <= 0) near a lower one, free sign near both (an equality); likewise ±e_i for the
/// bounds. Coefficients y of the columns fitting b = -∇f are multipliers().
struct ActiveColumns {
  Eigen::Index m = 0;        ///< rows of the problem
  Eigen::MatrixXd A;         ///< n × k
  Eigen::VectorXd b;         ///< -∇f
  std::vector<char> free;    ///< column k's coefficient has either sign
  std::vector<double> sign;  ///< +1, -1 or 0 (free) per column
  std::vector<int> row;      ///< the row of each column, -1 for a bound
  std::vector<int> bound;    ///< the variable of each column, -1 for a row

  /// λ (size m) and z (size n) of the column coefficients y (size k).
  void multipliers(const Eigen::VectorXd& y, Eigen::VectorXd& lambda, Eigen::VectorXd& z) const;
};

/// The columns of the rows and bounds of `point` within `active` (their own units) of a bound.
ActiveColumns activeColumns(const KktPoint& point, double active);

}  // namespace pemo::solvers::detail
