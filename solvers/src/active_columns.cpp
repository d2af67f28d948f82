#include "active_columns.hpp"

#include <cmath>

namespace pemo::solvers::detail {

namespace {

// Whether value is within `active` of a finite bound, and the column's sign (0: of both).
bool activeSign(double value, double lower, double upper, double active, double& sign) {
  const bool nearUpper = std::isfinite(upper) && upper - value <= active;
  const bool nearLower = std::isfinite(lower) && value - lower <= active;
  sign = nearUpper && nearLower ? 0.0 : (nearUpper ? 1.0 : -1.0);
  return nearUpper || nearLower;
}

}  // namespace

ActiveColumns activeColumns(const KktPoint& p, double active) {
  const Eigen::Index n = p.x.size();
  ActiveColumns a;
  a.m = p.c.size();
  std::vector<int> columnOfRow(static_cast<std::size_t>(a.m), -1);
  auto add = [&](double sign, int row, int bound) {
    a.sign.push_back(sign);
    a.free.push_back(sign == 0.0);
    a.row.push_back(row);
    a.bound.push_back(bound);
  };
  for (Eigen::Index j = 0; j < a.m; ++j) {
    double sign = 0.0;
    if (!activeSign(p.c[j], p.cLower[j], p.cUpper[j], active, sign)) continue;
    columnOfRow[static_cast<std::size_t>(j)] = static_cast<int>(a.sign.size());
    add(sign, static_cast<int>(j), -1);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    double sign = 0.0;
    if (activeSign(p.x[i], p.xLower[i], p.xUpper[i], active, sign))
      add(sign, -1, static_cast<int>(i));
  }
  const auto k = static_cast<Eigen::Index>(a.sign.size());
  a.A = Eigen::MatrixXd::Zero(n, k);
  for (std::size_t e = 0; e < p.entries.size(); ++e) {
    const int column = columnOfRow[static_cast<std::size_t>(p.entries[e].row)];
    if (column >= 0)
      a.A(p.entries[e].col, column) = p.jacobian[static_cast<Eigen::Index>(e)] *
                                      (a.sign[static_cast<std::size_t>(column)] < 0 ? -1.0 : 1.0);
  }
  for (Eigen::Index column = 0; column < k; ++column) {
    const int i = a.bound[static_cast<std::size_t>(column)];
    if (i >= 0) a.A(i, column) = a.sign[static_cast<std::size_t>(column)] < 0 ? -1.0 : 1.0;
  }
  a.b = -p.gradient;
  return a;
}

void ActiveColumns::multipliers(const Eigen::VectorXd& y, Eigen::VectorXd& lambda,
                                Eigen::VectorXd& z) const {
  lambda = Eigen::VectorXd::Zero(m);
  z = Eigen::VectorXd::Zero(A.rows());
  for (std::size_t column = 0; column < sign.size(); ++column) {
    const double value = y[static_cast<Eigen::Index>(column)] * (sign[column] < 0 ? -1.0 : 1.0);
    if (row[column] >= 0)
      lambda[row[column]] = value;
    else
      z[bound[column]] = value;
  }
}

}  // namespace pemo::solvers::detail
