// `pemo paper`: the paper's three studies with both backends, and a report that says whether
// pemo reproduces what the paper found.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "example_files.hpp"
#include "paper_claims.hpp"
#include "pemo/core/atomic_file.hpp"
#include "pemo/core/error.hpp"
#include "pemo/core/exit_status.hpp"
#include "report.hpp"
#include "run_control.hpp"
#include "solution_metrics.hpp"
#include "solve_session.hpp"

namespace pemo::app {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kTasks = {kTimeOptimal, kJointLoad, kVerticalTorque};
const std::vector<std::string> kBackends = {"slsqp", "ipopt"};

struct PaperArgs {
  std::string out = "out/paper";
  std::string examples;
};

std::string problemsDir(const PaperArgs& args) {
  if (!args.examples.empty()) return args.examples;
  const auto found = findExampleDir("humanoid_arm");
  if (!found)
    throw InputError(
        "examples/humanoid_arm: not found next to the pemo executable nor in the source tree; "
        "give it with --examples DIR");
  return *found;
}

PaperRun describe(const tasks::Task& task, const tasks::TaskResult& result,
                  const SolveOutputs& outputs, const std::string& folder) {
  PaperRun run;
  run.task = task.spec.name;
  run.backend = task.spec.solver;
  run.folder = folder;
  run.status = solvers::toString(result.solve.status);
  run.success = result.success(task.spec.verify.tolerance);
  run.finalTime = result.trajectory.finalTime();
  run.objective = result.cost;
  run.iterations = result.iterations;
  run.solveTime = result.solveTime;
  run.worstViolation = result.verification.worst();
  run.metrics = solutionMetrics(outputs.samples, task.model.jointNames(), task.spec.limits);
  run.figures = outputs.figures;
  return run;
}

void runPaper(const PaperArgs& args, Context& ctx) {
  installInterruptHandlers();
  const std::string dir = problemsDir(args);
  // Every problem is loaded before anything is written, so a broken installation leaves no
  // half-made report folder.
  struct Job {
    tasks::Task task;
    std::string folder;
  };
  std::vector<Job> jobs;
  for (const auto& name : kTasks)
    for (const auto& backend : kBackends)
      jobs.push_back({loadProblem((fs::path(dir) / (name + ".yaml")).string(),
                                  {"solver.backend=" + backend}, ctx),
                      name + "_" + backend});

  std::vector<PaperRun> runs;
  bool allSolved = true;
  for (auto& job : jobs) {
    const std::string label = job.task.spec.name + " with " + job.task.spec.solver;
    ctx.log.progress("paper: solving " + label);
    const auto options = progressOptions(job.task, ctx.log, 0);
    auto result = tasks::solveTask(job.task, options, ctx.log);
    markInterrupted(result);
    const auto outputs =
        writeSolveOutputs((fs::path(args.out) / job.folder).string(), job.task, result, ctx.log);
    runs.push_back(describe(job.task, result, outputs, job.folder));
    const auto& run = runs.back();
    allSolved = allSolved && run.success;
    char line[256];
    std::snprintf(line, sizeof line,
                  "paper: %s: %s%s, t_f %.4f s, objective %.6g, %d iterations, %.3f s, worst "
                  "violation %.1e",
                  label.c_str(), run.status.c_str(), run.success ? "" : " (FAILED)", run.finalTime,
                  run.objective, run.iterations, run.solveTime, run.worstViolation);
    ctx.log.progress(line);
  }

  const auto verdicts = judgeClaims(runs, kBackends);
  const auto report = (fs::path(args.out) / "report.md").string();
  writeFileAtomically(report, paperReport(runs, verdicts));
  bool allPass = true;
  for (const auto& v : verdicts) {
    allPass = allPass && v.pass;
    ctx.log.info(std::string(v.pass ? "PASS" : "FAIL") + " [" + v.backend + "] " + v.claim + " — " +
                 v.evidence);
  }
  ctx.log.info("report: " + report);
  ctx.exitStatus =
      static_cast<int>(allSolved && allPass ? ExitStatus::Solved : ExitStatus::NotSolved);
}

}  // namespace

void register_paper(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<PaperArgs>();
  auto* cmd = app.add_subcommand(
      "paper", "Solve the paper's three tasks with slsqp and ipopt; write a report with figures");
  cmd->add_option("--out", args->out, "Output folder")->type_name("DIR")->capture_default_str();
  cmd->add_option("--examples", args->examples,
                  "Folder of the paper's problem files (default: the shipped humanoid_arm)")
      ->type_name("DIR");
  cmd->callback([args, &ctx] { runPaper(*args, ctx); });
}

}  // namespace pemo::app
