#pragma once

/// @file task.hpp
/// A point-to-point task end to end: load a problem file (model, cost plugin, settings), solve
/// it with a backend, verify on a dense grid, refine if asked.

#include <memory>
#include <string>
#include <vector>

#include "pemo/core/log.hpp"
#include "pemo/multibody/model.hpp"
#include "pemo/solvers/solve_result.hpp"
#include "pemo/solvers/solver_options.hpp"
#include "pemo/spline/joint_trajectory.hpp"
#include "pemo/tasks/cost_plugin.hpp"
#include "pemo/tasks/task_spec.hpp"
#include "pemo/tasks/verification.hpp"

namespace pemo::tasks {

/// A loaded task: the model (limits as used), the validated specification and its cost.
struct Task {
  multibody::Model model;
  TaskSpec spec;
  std::unique_ptr<CostInstance> cost;
};

/// Reads, validates and loads the problem file at `path`: the URDF (relative to the file), the
/// cost plugin (found through `plugins`, whose problemDir is set to the file's folder). Each of
/// `overrides` is "key.path=value" (e.g. "trajectory.samples=200", "solver.backend=ipopt")
/// and replaces that key before validation.
/// @throws pemo::InputError naming the file and the key path; pemo::ModelError;
///         pemo::PluginError.
Task loadTask(const std::string& path, const std::vector<std::string>& overrides = {},
              PluginSearchPaths plugins = {});

/// A restart of a round's backend after an early stop (SolverOptions::restarts).
struct Continuation {
  int round = 0;  ///< 1-based refinement round
  solvers::Restart restart;
};

/// Outcome of solveTask(): the last round's solve, the trajectory and its verification.
struct TaskResult {
  solvers::SolveResult solve;          ///< last round (status, x, counts of that round)
  spline::JointTrajectory trajectory;  ///< the solution (or the last iterate)
  spline::JointTrajectory initialGuess;
  Verification verification;    ///< on the dense grid
  double cost = 0.0;            ///< J at the solution (equals solve.objective)
  int rounds = 1;               ///< solves run (1 + refinement rounds)
  int constraintSamples = 0;    ///< samples of the last round (grows with refinement)
  int iterations = 0;           ///< summed over rounds
  int evaluations = 0;          ///< problem evaluations (value + derivative calls), summed
  double solveTime = 0.0;       ///< wall time of all rounds [s]
  double evaluationTime = 0.0;  ///< of which inside pemo's evaluations [s]
  std::vector<Continuation> continuations;  ///< restarts after early stops, every round
  /// The solver succeeded (its point certified optimal by pemo's KKT check) and the dense grid
  /// shows no violation above the tolerance.
  bool success(double tolerance) const;
};

/// Solves `task` with its backend (task.spec.solver) and `options` (task.spec.solverOptions
/// with the caller's callback, usually). Never throws for a solver failure: the status says it.
/// @throws pemo::InputError for an unknown backend or options it rejects.
TaskResult solveTask(Task& task, const solvers::SolverOptions& options, Log& log);

}  // namespace pemo::tasks
