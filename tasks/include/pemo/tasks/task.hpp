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

struct ParsedProblem;

/// loadTask() for a problem already parsed (parseProblemText), from the file at `path`.
Task loadParsedTask(ParsedProblem&& parsed, const std::string& path, PluginSearchPaths plugins);

/// A copy of `task` with a cost instance of its own (same plugin and parameters), so that the
/// copy can be solved on another thread. @throws pemo::PluginError if the plugin refuses.
Task copyTask(const Task& task);

/// One start of a multi-start solve (solveTaskFromStarts), as summary.json lists it.
struct StartRecord {
  int index = 0;              ///< 0: the task's own initial guess; k >= 1: perturbed
  unsigned seed = 0;          ///< seed of the perturbation (0 for start 0)
  double perturbation = 0.0;  ///< [rad | m] its standard deviation
  std::string status;         ///< solvers::toString of the last round's status
  bool success = false;       ///< TaskResult::success at the spec's tolerance
  double objective = 0.0;     ///< J
  double finalTime = 0.0;     ///< [s]
  int iterations = 0;
  double solveTime = 0.0;  ///< [s]
};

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
  /// Filled by solveTaskFromStarts() when spec.starts.count > 1: every start in index order;
  /// this result is the one of starts[bestStart].
  std::vector<StartRecord> starts;
  int bestStart = 0;
  std::vector<Continuation> continuations;  ///< restarts after early stops, every round
  /// Normalized time of every via point (spec order) at the solution: the given ones, and the
  /// solved free ones.
  Eigen::VectorXd viaTimes;
  /// The solver succeeded (its point certified optimal by pemo's KKT check) and the dense grid
  /// shows no violation above the tolerance.
  bool success(double tolerance) const;
};

/// Solves `task` with its backend (task.spec.solver) and `options` (task.spec.solverOptions
/// with the caller's callback, usually). options.maxWallTime bounds all rounds together; a
/// refinement round that is due when it has run out ends the solve with status TimeLimit.
/// Never throws for a solver failure: the status says it.
/// @throws pemo::InputError for an unknown backend or options it rejects.
TaskResult solveTask(Task& task, const solvers::SolverOptions& options, Log& log);

}  // namespace pemo::tasks
