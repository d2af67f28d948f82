// `pemo paper`: the paper's three studies with both backends, and a report that says whether
// pemo reproduces what the paper found.

#include <atomic>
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
#include "pemo/tasks/multi_start.hpp"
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
  int starts = kPaperStarts;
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
  run.starts = result.starts;
  run.bestStart = result.bestStart;
  return run;
}

void runPaper(const PaperArgs& args, Context& ctx) {
  installInterruptHandlers();
  const std::string dir = problemsDir(args);
  // Every problem is loaded before anything is written, so a broken installation leaves no
  // half-made report folder.
  struct Group {
    tasks::Task task;  ///< start 0
    std::string folder;
    std::vector<int> jobs;  ///< index of each start in `jobs`, start order
  };
  std::vector<Group> groups;
  for (const auto& name : kTasks)
    for (const auto& backend : kBackends)
      groups.push_back(
          {loadProblem((fs::path(dir) / (name + ".yaml")).string(),
                       {"solver.backend=" + backend, "solver.starts=" + std::to_string(args.starts),
                        "solver.start_perturbation=" + std::to_string(kPaperPerturbation)},
                       ctx),
           name + "_" + backend,
           {}});
  // Start by start, so that the two backends alternate in the queue: Ipopt solves one at a time
  // and the other core takes the next SLSQP start meanwhile.
  std::vector<tasks::Task> jobs;
  std::vector<solvers::SolverOptions> options;
  for (int k = 0; k < args.starts; ++k)
    for (auto& group : groups) {
      group.jobs.push_back(static_cast<int>(jobs.size()));
      jobs.push_back(tasks::copyTask(group.task));
      jobs.back().spec = tasks::startSpec(group.task.spec, k);
      options.push_back(progressOptions(jobs.back(), ctx.log, 0));
    }
  ctx.log.progress("paper: " + std::to_string(jobs.size()) + " solves (" +
                   std::to_string(kTasks.size()) + " tasks x " + std::to_string(kBackends.size()) +
                   " backends x " + std::to_string(args.starts) + " starts)");
  std::atomic<int> done{0};
  const int total = static_cast<int>(jobs.size());
  auto results = tasks::solveTasks(jobs, options, ctx.log, 0, [&](int i, const auto& r) {
    const auto& spec = jobs[static_cast<std::size_t>(i)].spec;
    const int k = i / static_cast<int>(groups.size());
    const auto record = tasks::startRecord(spec, k, r);
    char line[256];
    std::snprintf(line, sizeof line,
                  "paper: [%d/%d] %s with %s, start %d: %s%s, objective %.6g, %.3f s", ++done,
                  total, spec.name.c_str(), spec.solver.c_str(), k, record.status.c_str(),
                  record.success ? "" : " (not a solution)", record.objective, record.solveTime);
    ctx.log.progress(line);
  });

  PaperFindings findings;
  findings.starts = args.starts;
  findings.perturbation = kPaperPerturbation;
  bool allSolved = true;
  for (auto& group : groups) {
    std::vector<tasks::TaskResult> mine;
    for (int j : group.jobs) mine.push_back(std::move(results[static_cast<std::size_t>(j)]));
    const double tolerance = group.task.spec.verify.tolerance;
    const int best = tasks::bestResult(mine, tolerance);
    const int chosen = best < 0 ? 0 : best;
    const auto& task = jobs[static_cast<std::size_t>(group.jobs[chosen])];
    tasks::TaskResult result = std::move(mine[chosen]);
    for (int k = 0; k < args.starts; ++k)
      result.starts.push_back(tasks::startRecord(jobs[static_cast<std::size_t>(group.jobs[k])].spec,
                                                 k, k == chosen ? result : mine[k]));
    result.bestStart = chosen;
    markInterrupted(result);
    const auto outputs =
        writeSolveOutputs((fs::path(args.out) / group.folder).string(), task, result, ctx.log);
    findings.runs.push_back(describe(task, result, outputs, group.folder));
    const auto& run = findings.runs.back();
    allSolved = allSolved && run.success;
    char line[256];
    std::snprintf(line, sizeof line,
                  "paper: %s with %s: best start %d: %s%s, t_f %.4f s, objective %.6g, %d "
                  "iterations, %.3f s, worst violation %.1e",
                  run.task.c_str(), run.backend.c_str(), chosen, run.status.c_str(),
                  run.success ? "" : " (FAILED)", run.finalTime, run.objective, run.iterations,
                  run.solveTime, run.worstViolation);
    ctx.log.progress(line);
  }

  findings.best = bestRuns(findings.runs);
  findings.verdicts = judgeClaims(findings.best, {kBest});
  findings.backendVerdicts = judgeClaims(findings.runs, kBackends);
  const auto report = (fs::path(args.out) / "report.md").string();
  writeFileAtomically(report, paperReport(findings));
  bool allPass = true;
  for (const auto& v : findings.verdicts) {
    allPass = allPass && v.pass;
    ctx.log.info(std::string(v.pass ? "PASS " : "FAIL ") + v.claim + " — " + v.evidence);
    for (const auto& b : findings.backendVerdicts)
      if (b.claim == v.claim)
        ctx.log.info(std::string("  ") + b.backend + ": " + holdsWord(b.pass));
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
  cmd->add_option("--starts", args->starts,
                  "Starts per task and backend (the paper's guess and K-1 perturbed ones)")
      ->type_name("K")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->callback([args, &ctx] { runPaper(*args, ctx); });
}

}  // namespace pemo::app
