#pragma once

/// @file multi_start.hpp
/// Solving several tasks at once on the machine's cores, and one task from several starts
/// (TaskSpec::starts) keeping the best certified optimum: the tasks are non-convex, and the
/// best of a fixed set of starts is a better estimate of the optimum than any one start.

#include <functional>
#include <vector>

#include "pemo/core/log.hpp"
#include "pemo/solvers/solver_options.hpp"
#include "pemo/tasks/task.hpp"

namespace pemo::tasks {

/// `spec` for start `index` (see StartsSpec): index 0 is `spec` itself; index k >= 1 perturbs
/// the initial guess by spec.starts.perturbation with seed spec.trajectory.seed + k - 1.
TaskSpec startSpec(const TaskSpec& spec, int index);

/// Solves every task (each with its own cost instance) with `options[i]` (one entry per task,
/// or one for all) on `threads` worker threads (0: one per hardware thread, at most one per
/// task), in order of the list as workers become free; results in the same order. Backends
/// that are not thread-safe serialize themselves (Ipopt), so list tasks of different backends
/// alternately to keep the cores busy. The first exception a solve throws is rethrown after
/// every worker has finished. `finished(i, result)`, if given, is called on the worker thread
/// as soon as task i is solved (so it must be thread-safe; Log is).
std::vector<TaskResult> solveTasks(
    std::vector<Task>& tasks, const std::vector<solvers::SolverOptions>& options, Log& log,
    int threads = 0, const std::function<void(int, const TaskResult&)>& finished = {});

/// Index of the best result: the lowest cost among the successful ones (TaskResult::success
/// at `tolerance`), the first on a tie; -1 when none succeeded.
int bestResult(const std::vector<TaskResult>& results, double tolerance);

/// Solves `task` from task.spec.starts.count starts (one: solveTask itself) and returns the
/// best result, or start 0's when no start succeeded, with TaskResult::starts listing every
/// start. Progress: one line per finished start.
TaskResult solveTaskFromStarts(Task& task, const solvers::SolverOptions& options, Log& log,
                               int threads = 0);

/// StartRecord of start `index` from its spec and result.
StartRecord startRecord(const TaskSpec& spec, int index, const TaskResult& result);

}  // namespace pemo::tasks
