#pragma once

#include <vector>

#include <nlopt.h>
#include <Eigen/Core>

#include "pemo/solvers/evaluator.hpp"
#include "variable_map.hpp"

namespace pemo::solvers::detail {

/// NLopt wants g(x) <= 0 and h(x) = 0 with dense gradients; pemo has two-sided rows with a
/// sparse Jacobian. A one-sided row becomes `sign * (c_row - bound)`; a row bounded on both sides
/// becomes ONE row `|c_row - center| - halfWidth`, because SLSQP's subproblem costs grow with the
/// row count and only one side of a row can be active. The kink at the center lies a half width
/// inside the feasible set, where the row is inactive and its multiplier zero, so the Lagrangian
/// stays smooth where it matters. The sparse Jacobian is scattered into NLopt's dense layout.
///
/// Rows are numbered as RowScreen numbers them: the m rows of c, then the n variable bounds.
/// The bounds become rows only when the run's VariableMap is not the identity (NLopt then sees
/// y, whose bounds are not boxes); otherwise NLopt takes them as bounds.
class ConstraintRows {
 public:
  /// The rows with keep[row] set (RowScreen), one-sided or two-sided as above, in the variables
  /// of `map` (which must outlive this object).
  ConstraintRows(Evaluator& evaluator, bool equalities, const std::vector<char>& keep,
                 const VariableMap& map);

  unsigned size() const { return static_cast<unsigned>(rows_.size()); }

  /// NLopt mconstraint callback; `data` is a ConstraintRows*.
  static void evaluate(unsigned m, double* result, unsigned n, const double* y, double* grad,
                       void* data);

  /// Set before optimizing so a failed evaluation can stop the run.
  void setOptimizer(nlopt_opt opt) { opt_ = opt; }

 private:
  struct Row {
    int source;    // row of c, or m + variable
    double sign;   // +1: c - bound, -1: bound - c; 0: two-sided, |c - bound| - halfWidth
    double bound;  // the bound, or the center of a two-sided row
    double halfWidth;
  };

  Evaluator& evaluator_;
  const VariableMap& map_;
  std::vector<Row> rows_;
  std::vector<std::vector<int>> targets_;  // per row of c: indices into rows_
  std::vector<double> signs_;              // per NLopt row, at the last evaluation
  Eigen::VectorXd x_, c_, jac_;
  Eigen::MatrixXd dense_;  // gradients in x, rows_ × n, when the map is not the identity
  nlopt_opt opt_ = nullptr;
};

}  // namespace pemo::solvers::detail
