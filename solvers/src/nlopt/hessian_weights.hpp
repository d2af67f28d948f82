#pragma once

#include <Eigen/Core>

#include "pemo/solvers/evaluator.hpp"

namespace pemo::solvers::detail {

/// Multipliers weighting the Lagrangian Hessian a VariableMap is built from, at x: a
/// regularized least-squares fit of ∇f + Jᵀλ + z = 0 on the rows and bounds within `active`
/// (their own units) of a bound there (see regularizedSignConstrainedLeastSquares), unique
/// where many multipliers fit; empty when x cannot be evaluated. Not the certificate's
/// multipliers, which are the plain fit.
Eigen::VectorXd hessianWeights(Evaluator& evaluator, const Eigen::VectorXd& x, double active);

}  // namespace pemo::solvers::detail
