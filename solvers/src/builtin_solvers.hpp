#pragma once

#include <memory>

#include "pemo/solvers/solver.hpp"

// Factories of the backends compiled into pemo, used by the registry only.
namespace pemo::solvers::detail {

std::unique_ptr<Solver> makeSlsqpSolver();
std::unique_ptr<Solver> makeMmaSolver();
std::unique_ptr<Solver> makeCcsaqSolver();
std::unique_ptr<Solver> makeIpoptSolver();

}  // namespace pemo::solvers::detail
