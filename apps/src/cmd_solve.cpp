// `pemo solve PROBLEM.yaml`: one problem file solved, verified and written out.

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "cost_check_report.hpp"
#include "heap_policy.hpp"
#include "pemo/core/exit_status.hpp"
#include "pemo/tasks/multi_start.hpp"
#include "pemo/tasks/stopped_solve.hpp"
#include "run_control.hpp"
#include "solve_session.hpp"
#include "solve_watchdog.hpp"

namespace pemo::app {
namespace {

struct SolveArgs {
  std::string problem;
  std::string solver;
  std::string out;
  std::vector<std::string> sets;
  int every = 1;
  int starts = 0;  // 0: as the problem file says
};

std::string limitMessage(double limit) {
  return "wall-time limit of " + std::to_string(limit) + " s reached (counted from pemo's start)";
}

// Writes the result folder (the figures get what is left of `limit` plus half its slack, minus
// a margin for the summary after them) and prints the closing lines.
void writeAndReport(const tasks::Task& task, const tasks::TaskResult& result,
                    const std::string& dir, double limit, Context& ctx,
                    SolveWatchdog* watchdog = nullptr) {
  const double slack = std::max(1.0, 0.1 * limit);
  std::function<void(bool)> committing;
  if (watchdog) committing = [watchdog](bool on) { watchdog->markCommitting(on); };
  const auto outputs =
      writeSolveOutputs(dir, task, result, ctx.log, limit + 0.5 * slack, committing);
  ctx.log.info(solveSummaryText(task, result, outputs));
  ctx.exitStatus = static_cast<int>(
      result.success(task.spec.verify.tolerance) ? ExitStatus::Solved : ExitStatus::NotSolved);
}

void solveAndWrite(tasks::Task& task, const solvers::SolverOptions& options, const std::string& dir,
                   double limit, Context& ctx, SolveWatchdog* watchdog = nullptr) {
  auto result = tasks::solveTaskFromStarts(task, options, ctx.log);
  if (watchdog) watchdog->markWriting();
  markInterrupted(result);
  if (result.solve.status == solvers::SolveStatus::TimeLimit)
    result.solve.message = limitMessage(limit);
  writeAndReport(task, result, dir, limit, ctx, watchdog);
}

void runSolve(const SolveArgs& args, Context& ctx) {
  auto overrides = args.sets;
  if (!args.solver.empty()) overrides.push_back("solver.backend=" + args.solver);
  if (args.starts > 0) overrides.push_back("solver.starts=" + std::to_string(args.starts));
  // Loading and solving validate everything before the output folder exists, so invalid input
  // leaves nothing behind.
  installInterruptHandlers();
  setActivity("loading " + args.problem);
  auto task = loadProblem(args.problem, overrides, ctx);
  testSignalAt("load");
  if (task.spec.checkCostDerivatives && !reportCostCheck(task, {}, std::cout, ctx.log)) {
    ctx.exitStatus = static_cast<int>(ExitStatus::NotSolved);
    return;
  }
  const auto footprint = estimateSolveFootprint(task);
  checkFitsAddressSpace(footprint);
  ctx.log.info("solving " + task.spec.name + " (" + task.spec.file + ") with " + task.spec.solver);
  // Iteration lines of starts solved at once would interleave: one line per start instead.
  const bool oneStart = task.spec.starts.count == 1;
  auto options = progressOptions(task, ctx.log, oneStart ? args.every : 0);
  // max_wall_time counts from pemo's start: loading, every round and the figures share it.
  const double limit = options.maxWallTime;
  const std::string dir = args.out.empty() ? "out/" + task.spec.name : args.out;
  setActivity("setting up and solving; the largest part is " + footprint.what);
  const double solveStart = runElapsed();
  if (!std::isfinite(limit)) {
    solveAndWrite(task, options, dir, limit, ctx);
    return;
  }
  options.maxWallTime = std::max(1e-3, limit - runElapsed());
  // The result is due by the limit plus the slack it allows (a second or 10 %): a child still
  // solving a quarter of the slack after the limit is stopped, which leaves the rest for the
  // result written from its last iterate. A tenth was too little for a small problem on a loaded
  // machine to get from its own stop at the limit (certificate, verification) to its write.
  const double slack = std::max(1.0, 0.1 * limit);
  SolveWatchdog watchdog(task.spec.trajectory.controlPoints * task.model.nq() + 1,
                         task.spec.starts.count);
  if (watchdog.forkSolver(limit + 0.25 * slack, limit + slack)) {
    auto progress = options.onIteration;
    options.onIteration = [&watchdog, progress](const solvers::IterationInfo& info) {
      watchdog.record(info);
      return progress(info);
    };
    solveAndWrite(task, options, dir, limit, ctx, &watchdog);
    return;
  }
  switch (watchdog.outcome()) {
    case SolveWatchdog::Outcome::Finished:
      ctx.exitStatus = watchdog.exitStatus();
      return;
    case SolveWatchdog::Outcome::WriteLate:
      throw InterruptedWrite("writing " + dir + " did not end within the wall-time limit of " +
                             std::to_string(limit) + " s and its slack; the previous result " +
                             "there is unchanged");
    case SolveWatchdog::Outcome::Stopped:
      break;
  }
  const auto iterate = watchdog.bestIterate(options.constraintTolerance);
  const int iterations = watchdog.iterations();
  const int starts = task.spec.starts.count;
  const std::string kept =
      iterate.x.size() == 0 ? "it had reported no iterate: the result is the initial guess"
      : starts > 1          ? "the result is the best of the " + std::to_string(starts) +
                         " starts' last iterates (start " + std::to_string(iterate.start) + ")"
                   : "the result is the last iterate it reported";
  auto result = tasks::stoppedTaskResult(
      task, iterate.x, solvers::SolveStatus::TimeLimit,
      limitMessage(limit) + " in a backend step that had not returned; " + kept, iterations,
      runElapsed() - solveStart);
  if (starts > 1) {
    result.bestStart = iterate.start;
    result.starts = {
        tasks::startRecord(tasks::startSpec(task.spec, iterate.start), iterate.start, result)};
  }
  writeAndReport(task, result, dir, limit, ctx);
}

}  // namespace

void register_solve(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<SolveArgs>();
  auto* cmd = app.add_subcommand(
      "solve", "Solve a problem file; write summary.json, trajectory.csv and figures");
  cmd->add_option("problem", args->problem, "Problem file (YAML)")->required()->type_name("FILE");
  cmd->add_option("--solver", args->solver, "Backend, overriding solver.backend (slsqp, ipopt)")
      ->type_name("NAME");
  cmd->add_option("--out", args->out, "Output folder (default: out/<problem name>)")
      ->type_name("DIR");
  cmd->add_option("--set", args->sets,
                  "Override a key of the problem file, e.g. trajectory.samples=200")
      ->type_name("KEY=VALUE")
      ->take_all();
  cmd->add_option("--starts", args->starts,
                  "Solve from K starts (the guess and K-1 perturbed ones, in parallel) and keep "
                  "the best certified optimum; overrides solver.starts")
      ->type_name("K")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--every", args->every, "Print a progress line every K iterations (0: none)")
      ->type_name("K")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->callback([args, &ctx] { runSolve(*args, ctx); });
}

}  // namespace pemo::app
