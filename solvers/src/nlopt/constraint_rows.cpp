#include "constraint_rows.hpp"

#include <algorithm>
#include <cmath>

namespace pemo::solvers::detail {

ConstraintRows::ConstraintRows(Evaluator& evaluator, bool equalities)
    : evaluator_(evaluator),
      targets_(static_cast<std::size_t>(evaluator.numConstraints())),
      c_(evaluator.numConstraints()),
      jac_(evaluator.jacobianNonzeros()) {
  const Eigen::VectorXd& lower = evaluator.constraintLower();
  const Eigen::VectorXd& upper = evaluator.constraintUpper();
  for (int j = 0; j < evaluator.numConstraints(); ++j) {
    auto add = [&](double sign, double bound) {
      targets_[static_cast<std::size_t>(j)].push_back(static_cast<int>(rows_.size()));
      rows_.push_back({j, sign, bound});
    };
    const bool isEquality = lower[j] == upper[j];
    if (equalities) {
      if (isEquality) add(1.0, upper[j]);
    } else if (!isEquality) {
      if (std::isfinite(upper[j])) add(1.0, upper[j]);
      if (std::isfinite(lower[j])) add(-1.0, lower[j]);
    }
  }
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
    result[i] = row.sign * (self.c_[row.source] - row.bound);
  }
  if (grad == nullptr) return;
  std::fill(grad, grad + std::size_t(m) * n, 0.0);
  const auto& structure = self.evaluator_.jacobianStructure();
  for (std::size_t k = 0; k < structure.size(); ++k) {
    for (const int target : self.targets_[static_cast<std::size_t>(structure[k].row)]) {
      grad[std::size_t(target) * n + std::size_t(structure[k].col)] =
          self.rows_[static_cast<std::size_t>(target)].sign *
          self.jac_[static_cast<Eigen::Index>(k)];
    }
  }
}

}  // namespace pemo::solvers::detail
