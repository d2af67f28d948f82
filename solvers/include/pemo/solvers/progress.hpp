#pragma once

#include <string>

#include "pemo/solvers/solver_options.hpp"

namespace pemo::solvers {

/// One compact progress line for an iteration, e.g.
/// "slsqp it    12  f  1.234568e+00  viol 3.1e-07  t 0.52 s" (no trailing newline).
std::string formatIterationLine(const std::string& solverName, const IterationInfo& info);

}  // namespace pemo::solvers
