#pragma once

#include <vector>

#include <nlopt.h>
#include <Eigen/Core>

#include "pemo/solvers/evaluator.hpp"

namespace pemo::solvers::detail {

/// NLopt wants g(x) <= 0 and h(x) = 0 with dense gradients; pemo has two-sided rows with a
/// sparse Jacobian. This turns every finite side of a row into one NLopt row
/// `sign * (c_row - bound)` and scatters the sparse Jacobian into NLopt's dense layout.
class ConstraintRows {
 public:
  ConstraintRows(Evaluator& evaluator, bool equalities);

  unsigned size() const { return static_cast<unsigned>(rows_.size()); }

  /// NLopt mconstraint callback; `data` is a ConstraintRows*.
  static void evaluate(unsigned m, double* result, unsigned n, const double* x, double* grad,
                       void* data);

  /// Set before optimizing so a failed evaluation can stop the run.
  void setOptimizer(nlopt_opt opt) { opt_ = opt; }

 private:
  struct Row {
    int source;   // row of c
    double sign;  // +1: c - bound, -1: bound - c
    double bound;
  };

  Evaluator& evaluator_;
  std::vector<Row> rows_;
  std::vector<std::vector<int>> targets_;  // per row of c: indices into rows_
  Eigen::VectorXd c_;
  Eigen::VectorXd jac_;
  nlopt_opt opt_ = nullptr;
};

}  // namespace pemo::solvers::detail
