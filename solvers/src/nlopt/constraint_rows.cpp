#include "constraint_rows.hpp"

#include <algorithm>
#include <cmath>

namespace pemo::solvers::detail {

ConstraintRows::ConstraintRows(Evaluator& evaluator, bool equalities, const std::vector<char>& keep,
                               const VariableMap& map)
    : evaluator_(evaluator),
      map_(map),
      targets_(static_cast<std::size_t>(evaluator.numConstraints())),
      x_(evaluator.numVariables()),
      c_(evaluator.numConstraints()),
      jac_(evaluator.jacobianNonzeros()) {
  const int m = evaluator.numConstraints();
  const int rows = map.identity() ? m : m + evaluator.numVariables();
  for (int j = 0; j < rows; ++j) {
    if (!keep[static_cast<std::size_t>(j)]) continue;
    const double lower = j < m ? evaluator.constraintLower()[j] : evaluator.variableLower()[j - m];
    const double upper = j < m ? evaluator.constraintUpper()[j] : evaluator.variableUpper()[j - m];
    auto add = [&](double sign, double bound, double halfWidth) {
      if (j < m) targets_[static_cast<std::size_t>(j)].push_back(static_cast<int>(rows_.size()));
      rows_.push_back({j, sign, bound, halfWidth});
    };
    const bool isEquality = lower == upper;
    if (equalities) {
      if (isEquality) add(1.0, upper, 0.0);
    } else if (!isEquality) {
      if (std::isfinite(upper) && std::isfinite(lower)) {
        add(0.0, 0.5 * (upper + lower), 0.5 * (upper - lower));
      } else {
        if (std::isfinite(upper)) add(1.0, upper, 0.0);
        if (std::isfinite(lower)) add(-1.0, lower, 0.0);
      }
    }
  }
  signs_.resize(rows_.size());
  if (!map.identity()) dense_.resize(static_cast<Eigen::Index>(rows_.size()), x_.size());
}

void ConstraintRows::evaluate(unsigned m, double* result, unsigned n, const double* y, double* grad,
                              void* data) {
  auto& self = *static_cast<ConstraintRows*>(data);
  self.map_.toX(y, self.x_);
  const double* x = self.x_.data();
  const bool ok = self.evaluator_.constraints(x, self.c_.data()) &&
                  (grad == nullptr || self.evaluator_.jacobianValues(x, self.jac_.data()));
  if (!ok) {
    nlopt_force_stop(self.opt_);
    std::fill(result, result + m, HUGE_VAL);
    if (grad != nullptr) std::fill(grad, grad + std::size_t(m) * n, 0.0);
    return;
  }
  const int rowsOfC = self.evaluator_.numConstraints();
  for (unsigned i = 0; i < m; ++i) {
    const Row& row = self.rows_[i];
    const double value = row.source < rowsOfC ? self.c_[row.source] : x[row.source - rowsOfC];
    const double offset = value - row.bound;
    const double sign = row.sign != 0.0 ? row.sign : (offset < 0.0 ? -1.0 : 1.0);
    self.signs_[i] = sign;
    result[i] = sign * offset - row.halfWidth;
  }
  if (grad == nullptr) return;
  const bool identity = self.map_.identity();
  double* target = identity ? grad : self.dense_.data();
  // dense_ is column-major, NLopt's layout row-major.
  const std::size_t rowStride = identity ? n : 1;
  const std::size_t colStride = identity ? 1 : m;
  std::fill(target, target + std::size_t(m) * n, 0.0);
  const auto& structure = self.evaluator_.jacobianStructure();
  for (std::size_t k = 0; k < structure.size(); ++k) {
    for (const int t : self.targets_[static_cast<std::size_t>(structure[k].row)]) {
      target[std::size_t(t) * rowStride + std::size_t(structure[k].col) * colStride] =
          self.signs_[static_cast<std::size_t>(t)] * self.jac_[static_cast<Eigen::Index>(k)];
    }
  }
  if (identity) return;
  for (unsigned i = 0; i < m; ++i) {
    const Row& row = self.rows_[i];
    if (row.source >= rowsOfC) self.dense_(i, row.source - rowsOfC) = self.signs_[i];
  }
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> out(grad, m,
                                                                                         n);
  out.noalias() = self.dense_ * self.map_.matrix();
}

}  // namespace pemo::solvers::detail
