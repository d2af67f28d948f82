#pragma once

/// @file central_differences.hpp
/// The numerical-differentiation reference every exact derivative in the tests is checked
/// against: central differences, column by column.

#include <functional>

#include <Eigen/Core>

namespace pemo::test {

/// ∂f/∂x at x by central differences, the step of column i being step(x_i).
inline Eigen::MatrixXd centralDifferences(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& x,
    const std::function<double(double)>& step) {
  Eigen::MatrixXd d;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double h = step(x[i]);
    Eigen::VectorXd plus = x, minus = x;
    plus[i] += h;
    minus[i] -= h;
    const Eigen::VectorXd column = (f(plus) - f(minus)) / (2 * h);
    if (i == 0) d.resize(column.size(), x.size());
    d.col(i) = column;
  }
  return d;
}

}  // namespace pemo::test
