// `pemo bench PROBLEM...`: every problem with every backend, repeated, to compare backends by
// success, time and effort, and to show what exact derivatives buy over finite differences.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_stats.hpp"
#include "commands.hpp"
#include "figures.hpp"
#include "pemo/core/error.hpp"
#include "pemo/core/exit_status.hpp"
#include "pemo/core/result_stage.hpp"
#include "pemo/core/version.hpp"
#include "solve_session.hpp"
#include "summary_json.hpp"

namespace pemo::app {
namespace {

namespace fs = std::filesystem;
using json = Json;

/// Problem-file override that switches a task to finite-difference gradients (kept only for
/// this comparison).
constexpr const char* kFiniteDifferences = "solver.derivatives=finite_difference";
/// Overrides that perturb the initial guess for start k > 0.
constexpr const char* kPerturbationKey = "trajectory.initial_perturbation";
constexpr const char* kSeedKey = "trajectory.seed";
constexpr double kPerturbation = 0.05;

struct BenchArgs {
  std::vector<std::string> problems;
  std::vector<std::string> solvers{"slsqp", "ipopt"};
  int repeat = 5;
  int starts = 1;
  std::string out = "out/bench";
  bool finiteDifferences = false;
};

/// One problem x backend x derivative mode x start, and what its repeats measured.
struct Config {
  std::string problemFile, problem, backend;
  bool finiteDifferences = false;
  int start = 0;
  std::vector<std::string> overrides;
  std::string label() const { return backend + (finiteDifferences ? "/fd" : ""); }

  int successes = 0;
  std::vector<double> wall, cpu, solve, evaluation, backendTime;
  std::vector<std::string> statuses;
  int iterations = 0, evaluations = 0;
  double objective = 0.0, violation = 0.0;
};

// CPU time of the whole process (every thread) [s]: on a shared machine the wall time also
// counts other people's work, this does not.
double processCpuTime() {
  timespec now{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

std::string cpuName() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

json spreadJson(const Spread& s) {
  return {{"median", jsonNumber(s.median)},
          {"min", jsonNumber(s.min)},
          {"max", jsonNumber(s.max)},
          {"q1", jsonNumber(s.q1)},
          {"q3", jsonNumber(s.q3)}};
}

std::vector<Config> makeConfigs(const BenchArgs& args) {
  std::vector<Config> configs;
  for (const auto& file : args.problems)
    for (const bool fd : {false, true}) {
      if (fd && !args.finiteDifferences) continue;
      for (const auto& backend : args.solvers)
        for (int start = 0; start < args.starts; ++start) {
          Config c;
          c.problemFile = file;
          c.backend = backend;
          c.finiteDifferences = fd;
          c.start = start;
          c.overrides = {"solver.backend=" + backend};
          if (fd) c.overrides.emplace_back(kFiniteDifferences);
          if (start > 0) {
            c.overrides.push_back(std::string(kPerturbationKey) + "=" +
                                  std::to_string(kPerturbation));
            c.overrides.push_back(std::string(kSeedKey) + "=" + std::to_string(start));
          }
          configs.push_back(std::move(c));
        }
    }
  return configs;
}

void runConfig(Config& c, int repeat, Context& ctx) {
  for (int r = 0; r < repeat; ++r) {
    // A fresh task per repeat, so no state of an earlier solve (refined samples, caches)
    // makes a later one faster; loading is not timed.
    auto task = loadProblem(c.problemFile, c.overrides, ctx);
    c.problem = task.spec.name;
    const auto options = progressOptions(task, ctx.log, 0);
    const double cpuBegin = processCpuTime();
    const auto begin = std::chrono::steady_clock::now();
    const auto result = tasks::solveTask(task, options, ctx.log);
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - begin;
    c.wall.push_back(wall.count());
    c.cpu.push_back(processCpuTime() - cpuBegin);
    c.solve.push_back(result.solveTime);
    c.evaluation.push_back(result.evaluationTime);
    c.backendTime.push_back(result.solveTime - result.evaluationTime);
    c.statuses.emplace_back(solvers::toString(result.solve.status));
    c.successes += result.success(task.spec.verify.tolerance);
    c.iterations = result.iterations;
    c.evaluations = result.evaluations;
    c.objective = result.cost;
    c.violation = result.verification.worst();
  }
}

std::string tableRow(const Config& c, int repeat) {
  const auto w = spreadOf(c.wall);
  const auto e = spreadOf(c.evaluation);
  const auto b = spreadOf(c.backendTime);
  char line[320];
  std::snprintf(line, sizeof line,
                "%-18s %-9s %5d %3d/%-3d %9.2f %9.2f %9.2f %9.2f %6d %7d %14.7g %9.1e %9.2f %9.2f",
                c.problem.c_str(), c.label().c_str(), c.start, c.successes, repeat, 1e3 * w.median,
                1e3 * w.min, 1e3 * w.max, 1e3 * spreadOf(c.cpu).median, c.iterations, c.evaluations,
                c.objective, c.violation, 1e3 * e.median, 1e3 * b.median);
  return line;
}

json configJson(const Config& c, int repeat) {
  return {{"problem", c.problem},
          {"problem_file", c.problemFile},
          {"solver", c.backend},
          {"derivatives", c.finiteDifferences ? "finite_difference" : "exact"},
          {"start", c.start},
          {"overrides", c.overrides},
          {"repeats", repeat},
          {"success_rate", static_cast<double>(c.successes) / repeat},
          {"statuses", c.statuses},
          {"wall_time_s", spreadJson(spreadOf(c.wall))},
          {"cpu_time_s", spreadJson(spreadOf(c.cpu))},
          {"solve_time_s", spreadJson(spreadOf(c.solve))},
          {"evaluation_time_s", spreadJson(spreadOf(c.evaluation))},
          {"backend_time_s", spreadJson(spreadOf(c.backendTime))},
          {"iterations", c.iterations},
          {"evaluations", c.evaluations},
          {"objective", jsonNumber(c.objective)},
          {"max_violation", jsonNumber(c.violation)}};
}

void runBench(const BenchArgs& args, Context& ctx) {
  if (args.repeat < 1) throw InputError("--repeat: must be at least 1");
  if (args.starts < 1) throw InputError("--starts: must be at least 1");
  auto configs = makeConfigs(args);
  // Load every configuration once first: invalid input fails before anything runs or is
  // written.
  for (auto& c : configs) c.problem = loadProblem(c.problemFile, c.overrides, ctx).spec.name;

  std::ostringstream table;
  char head[320];
  std::snprintf(head, sizeof head, "%-18s %-9s %5s %7s %9s %9s %9s %9s %6s %7s %14s %9s %9s %9s",
                "problem", "solver", "start", "ok", "wall[ms]", "min[ms]", "max[ms]", "cpu[ms]",
                "iter", "evals", "objective", "violation", "eval[ms]", "backend");
  table << head << "\n";
  for (auto& c : configs) {
    ctx.log.progress("bench: " + c.problem + " with " + c.label() + " start " +
                     std::to_string(c.start) + " (" + std::to_string(args.repeat) + " repeats)");
    runConfig(c, args.repeat, ctx);
    table << tableRow(c, args.repeat) << "\n";
  }
  std::cout << table.str() << std::flush;

  // Performance profile: a "problem" is a problem file at one start; a "solver" a backend in
  // one derivative mode. Its cost is the median wall time, +inf unless every repeat succeeded.
  std::vector<std::string> labels;
  for (const auto& c : configs)
    if (std::find(labels.begin(), labels.end(), c.label()) == labels.end())
      labels.push_back(c.label());
  std::vector<std::vector<double>> costs;
  std::vector<json> profileProblems;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const auto& c = configs[i];
    if (c.label() != labels.front()) continue;
    std::vector<double> row(labels.size(), std::numeric_limits<double>::infinity());
    for (const auto& other : configs)
      if (other.problemFile == c.problemFile && other.start == c.start) {
        const auto s = static_cast<std::size_t>(
            std::find(labels.begin(), labels.end(), other.label()) - labels.begin());
        if (other.successes == args.repeat) row[s] = spreadOf(other.wall).median;
      }
    costs.push_back(row);
    profileProblems.push_back({{"problem", c.problem}, {"start", c.start}});
  }
  const auto profile = performanceProfile(labels, costs);

  json runs = json::array();
  for (const auto& c : configs) runs.push_back(configJson(c, args.repeat));
  json ratios = json::object();
  for (std::size_t s = 0; s < labels.size(); ++s) {
    json r = json::array();
    for (const double x : profile.ratios[s]) r.push_back(jsonNumber(x));
    ratios[labels[s]] = r;
  }
  const json bench = {
      {"pemo_version", PEMO_VERSION_STRING},
      {"machine", {{"cpu", cpuName()}, {"hardware_threads", std::thread::hardware_concurrency()}}},
      {"repeat", args.repeat},
      {"starts", args.starts},
      {"runs", runs},
      {"performance_profile",
       {{"cost", "median wall time [s]; null ratio = failed"},
        {"problems", profileProblems},
        {"ratios", ratios}}}};

  // The output folder is one result, as pemo solve's: staged, then swapped in whole.
  ResultStage stage(args.out, newRunId(), [&ctx, &args](bool first) {
    if (first) ctx.log.info("waiting: another pemo is writing " + args.out);
  });
  stage.write("bench.json",
              bench.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  stage.write("performance_profile.csv", performanceProfileCsv(profile));
  const FigureScript figure = performanceProfileFigure(labels, "performance_profile.csv");
  stage.write(figure.stem + ".gp", figure.script);
  RenderLimits limits;
  limits.writeScripts = false;
  limits.shownDir = args.out;
  for (const auto& svg : renderFigures(stage.path(""), {figure}, ctx.log, limits).made)
    stage.adopt(fs::path(svg).filename().string());
  stage.commit();
  const auto jsonPath = (fs::path(args.out) / "bench.json").string();
  ctx.log.info("wrote " + jsonPath + " and " + args.out + "/performance_profile.{csv,gp,svg}");

  bool allSolved = true;
  for (const auto& c : configs) allSolved = allSolved && c.successes == args.repeat;
  ctx.exitStatus = static_cast<int>(allSolved ? ExitStatus::Solved : ExitStatus::NotSolved);
}

}  // namespace

void register_bench(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand(
      "bench", "Solve problems with several backends repeatedly; compare time and effort");
  cmd->add_option("problems", args->problems, "Problem files (YAML)")
      ->required()
      ->type_name("FILE...");
  cmd->add_option("--solvers", args->solvers, "Backends to compare")
      ->delimiter(',')
      ->type_name("A,B")
      ->capture_default_str();
  cmd->add_option("--repeat", args->repeat, "Solves per problem and backend (median, spread)")
      ->type_name("N")
      ->capture_default_str();
  cmd->add_option("--starts", args->starts,
                  "Initial guesses per problem: the paper's, then K-1 perturbed ones")
      ->type_name("K")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Output folder for bench.json and the profile figure")
      ->type_name("DIR")
      ->capture_default_str();
  cmd->add_flag("--finite-differences", args->finiteDifferences,
                "Also run every problem with finite-difference gradients, for comparison");
  cmd->callback([args, &ctx] { runBench(*args, ctx); });
}

}  // namespace pemo::app
