#pragma once

// How the point-to-point NLP makes its Lagrangian Hessian, for backends that take one.

#include <vector>

#include <Eigen/Core>

#include "pemo/solvers/nlp_problem.hpp"

namespace pemo::tasks::detail {

class HessianStrategy {
 public:
  virtual ~HessianStrategy() = default;
  /// Lower triangle, fixed.
  virtual const std::vector<solvers::SparseEntry>& structure() const = 0;
  /// objFactor ∇²f + Σ λ_i ∇²c_i at x in structure() order. The shared sample state, the cost
  /// term and the constraint sets hold a derivative pass at x.
  virtual void evaluate(const Eigen::VectorXd& x, double objFactor, const Eigen::VectorXd& lambda,
                        Eigen::Ref<Eigen::VectorXd> values) = 0;
};

}  // namespace pemo::tasks::detail
