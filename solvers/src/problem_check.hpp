#pragma once

#include <string>

#include "pemo/solvers/nlp_problem.hpp"

namespace pemo::solvers::detail {

/// Empty when `problem` is well formed (sizes, bounds, x0, Jacobian and Hessian structure);
/// otherwise one line naming the first offending item.
std::string findProblemDefect(const NlpProblem& problem);

}  // namespace pemo::solvers::detail
