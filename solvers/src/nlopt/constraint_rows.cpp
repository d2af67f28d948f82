#include "constraint_rows.hpp"

#include <algorithm>
#include <cmath>

namespace pemo::solvers::detail {

ConstraintRows::ConstraintRows(Evaluator& evaluator, bool equalities, const std::vector<char>& keep)
    : evaluator_(evaluator),
      targets_(static_cast<std::size_t>(evaluator.numConstraints())),
      c_(evaluator.numConstraints()),
      jac_(evaluator.jacobianNonzeros()) {
  const Eigen::VectorXd& lower = evaluator.constraintLower();
  const Eigen::VectorXd& upper = evaluator.constraintUpper();
  for (int j = 0; j < evaluator.numConstraints(); ++j) {
    if (!keep[static_cast<std::size_t>(j)]) continue;
    auto add = [&](double sign, double bound, double halfWidth) {
      targets_[static_cast<std::size_t>(j)].push_back(static_cast<int>(rows_.size()));
      rows_.push_back({j, sign, bound, halfWidth});
    };
    const bool isEquality = lower[j] == upper[j];
    if (equalities) {
      if (isEquality) add(1.0, upper[j], 0.0);
    } else if (!isEquality) {
      if (std::isfinite(upper[j]) && std::isfinite(lower[j])) {
        add(0.0, 0.5 * (upper[j] + lower[j]), 0.5 * (upper[j] - lower[j]));
      } else {
        if (std::isfinite(upper[j])) add(1.0, upper[j], 0.0);
        if (std::isfinite(lower[j])) add(-1.0, lower[j], 0.0);
      }
    }
  }
  signs_.resize(rows_.size());
}

void ConstraintRows::evaluate(unsigned m, double* result, unsigned n, const double* x, double* grad,
                              void* data) {
  auto& self = *static_cast<ConstraintRows*>(data);
  const bool ok = self.evaluator_.constraints(x, self.c_.data()) &&
                  (grad == nullptr || self.evaluator_.jacobianValues(x, self.jac_.data()));
  if (!ok) {
    nlopt_force_stop(self.opt_);
    std::fill(result, result + m, HUGE_VAL);
    if (grad != nullptr) std::fill(grad, grad + std::size_t(m) * n, 0.0);
    return;
  }
  for (unsigned i = 0; i < m; ++i) {
    const Row& row = self.rows_[i];
    const double offset = self.c_[row.source] - row.bound;
    const double sign = row.sign != 0.0 ? row.sign : (offset < 0.0 ? -1.0 : 1.0);
    self.signs_[i] = sign;
    result[i] = sign * offset - row.halfWidth;
  }
  if (grad == nullptr) return;
  std::fill(grad, grad + std::size_t(m) * n, 0.0);
  const auto& structure = self.evaluator_.jacobianStructure();
  for (std::size_t k = 0; k < structure.size(); ++k) {
    for (const int target : self.targets_[static_cast<std::size_t>(structure[k].row)]) {
      grad[std::size_t(target) * n + std::size_t(structure[k].col)] =
          self.signs_[static_cast<std::size_t>(target)] * self.jac_[static_cast<Eigen::Index>(k)];
    }
  }
}

}  // namespace pemo::solvers::detail
