#pragma once

#include <functional>
#include <limits>
#include <map>
#include <string>

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"

namespace pemo::solvers {

/// Names of the common options, as used in problem files and `--set solver.<name>=...`.
namespace options {
inline constexpr const char* kTolerance = "tolerance";
inline constexpr const char* kConstraintTolerance = "constraint_tolerance";
inline constexpr const char* kMaxIterations = "max_iterations";
inline constexpr const char* kMaxWallTime = "max_wall_time";
inline constexpr const char* kPrintLevel = "print_level";
inline constexpr const char* kRestarts = "restarts";
/// Prefixes of backend pass-through keys in SolverOptions::backendOptions.
inline constexpr const char* kIpoptPrefix = "ipopt.";
inline constexpr const char* kNloptPrefix = "nlopt.";
}  // namespace options

/// What the iteration callback sees.
struct IterationInfo {
  int iteration = 0;          ///< backend iteration (SLSQP/MMA/CCSAQ: objective evaluations)
  double objective = 0.0;     ///< f at the latest evaluated point
  double maxViolation = 0.0;  ///< absolute max violation of bounds and constraints there
  double elapsed = 0.0;       ///< wall time since the solve started [s]
  /// That point (size n), valid during the call only; nullptr before any evaluation. A caller
  /// that may have to report the last iterate itself (a watchdog) copies it.
  const Eigen::VectorXd* x = nullptr;
  int start = 0;  ///< which start of a multi-start solve reports (tasks::solveTaskFromStarts)
};

/// Options every backend understands, plus checked backend-specific pass-through.
struct SolverOptions {
  /// Relative optimality tolerance (Ipopt `tol`; NLopt `ftol_rel` and `xtol_rel`).
  double tolerance = 1e-8;
  /// Absolute tolerance on bound and constraint violation; also what pemo uses to decide
  /// whether a backend's "solved" is feasible.
  double constraintTolerance = 1e-6;
  /// Ipopt: iterations; NLopt algorithms: objective evaluations (NLopt counts no iterations).
  int maxIterations = 3000;
  /// Wall-clock limit [s]; infinity = none.
  double maxWallTime = std::numeric_limits<double>::infinity();
  /// 0 = silent; Ipopt takes it as its print_level (0..12), NLopt MMA/CCSAQ as verbosity.
  int printLevel = 0;
  /// Restarts (0..5) of the backend from a feasible point pemo's optimality certificate refuses
  /// (status NotOptimal, e.g. SLSQP stopping on a small change of f), each from the previous
  /// stop (and its multipliers) with the tolerance tightened by Solver::kRestartFactor.
  int restarts = 3;
  /// Keys "ipopt.<option>" or "nlopt.<option>" with values as text, checked against what the
  /// chosen backend accepts before it runs; an unknown key or a bad value is a pemo::InputError.
  /// Keys with the other backend's prefix are ignored, so one map can serve every backend.
  std::map<std::string, std::string> backendOptions;
  /// The value of backendOptions[prefix + name] (prefix options::kIpoptPrefix or kNloptPrefix),
  /// or nullptr when that key is not set.
  const std::string* backendOption(const char* prefix, const char* name) const {
    const auto it = backendOptions.find(std::string(prefix) + name);
    return it == backendOptions.end() ? nullptr : &it->second;
  }
  /// Called once per iteration; returning false stops the solve with status UserStop.
  std::function<bool(const IterationInfo&)> onIteration;
};

}  // namespace pemo::solvers
