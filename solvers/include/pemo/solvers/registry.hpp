#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pemo/solvers/solver.hpp"

namespace pemo::solvers {

/// Creates a fresh backend; each call returns an independent object.
using SolverFactory = std::function<std::unique_ptr<Solver>()>;

/// Creates the backend registered as `name` ("slsqp", "ipopt", "mma", "ccsaq", ...). Throws
/// pemo::InputError listing the known names when there is none.
std::unique_ptr<Solver> makeSolver(const std::string& name);

/// Names of all registered backends, sorted.
std::vector<std::string> solverNames();

/// Adds (or replaces) a backend under `name`, e.g. one defined outside pemo.
void registerSolver(const std::string& name, SolverFactory factory);

}  // namespace pemo::solvers
