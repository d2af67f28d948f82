#include "solve_session.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "figures.hpp"
#include "pemo/core/atomic_file.hpp"
#include "pemo/core/error.hpp"
#include "summary_json.hpp"
#include "trajectory_csv.hpp"

namespace pemo::app {
namespace {

namespace fs = std::filesystem;

std::string printf1(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

}  // namespace

tasks::Task loadProblem(const std::string& path, const std::vector<std::string>& overrides,
                        const Context& ctx) {
  tasks::PluginSearchPaths paths;
  paths.extraDirs = ctx.pluginPaths;
  return tasks::loadTask(path, overrides, paths);
}

solvers::SolverOptions progressOptions(const tasks::Task& task, Log& log, int every) {
  solvers::SolverOptions options = task.spec.solverOptions;
  if (every <= 0) return options;
  options.onIteration = [&log, every](const solvers::IterationInfo& info) {
    if (info.iteration % every == 0) {
      char line[160];
      std::snprintf(line, sizeof line, "iter %5d  objective %+.8e  violation %.2e  %.3f s",
                    info.iteration, info.objective, info.maxViolation, info.elapsed);
      log.progress(line);
    }
    return true;
  };
  return options;
}

int denseGridPoints(const tasks::TaskSpec& spec) {
  return spec.verify.density * (spec.trajectory.samples - 1) + 1;
}

SolveOutputs writeSolveOutputs(const std::string& dir, const tasks::Task& task,
                               const tasks::TaskResult& result, Log& log) {
  SolveOutputs out;
  out.dir = dir;
  const fs::path root(dir);
  const fs::path figureDir = root / "figures";
  std::error_code error;
  fs::create_directories(figureDir, error);
  if (error) throw InputError(dir + ": cannot create the output folder (" + error.message() + ")");

  const auto joints = task.model.jointNames();
  out.samples = tasks::sampleSolution(task.model, result.trajectory, denseGridPoints(task.spec));

  const auto summary = (root / "summary.json").string();
  writeFileAtomically(
      summary,
      summaryJson(task, result).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) +
          "\n");
  out.files.push_back(summary);
  const auto csv = (root / "trajectory.csv").string();
  writeFileAtomically(csv, trajectoryCsv(out.samples, joints));
  out.files.push_back(csv);

  const auto scripts = solutionFigures(joints, task.spec.limits, joints.front());
  for (const auto& script : scripts)
    out.files.push_back((figureDir / (script.stem + ".gp")).string());
  for (const auto& svg : renderFigures(figureDir.string(), scripts, log)) {
    out.files.push_back(svg);
    out.figures.push_back(fs::path(svg).filename().string());
  }
  return out;
}

std::string solveSummaryText(const tasks::Task& task, const tasks::TaskResult& result,
                             const SolveOutputs& outputs) {
  const auto& v = result.verification;
  const double tolerance = task.spec.verify.tolerance;
  std::ostringstream s;
  s << task.spec.name << " with " << task.spec.solver << ": "
    << solvers::toString(result.solve.status)
    << (result.success(tolerance) ? " (verified and certified)" : " (NOT a solution)") << "\n"
    << "  t_f " << printf1("%.6g", result.trajectory.finalTime()) << " s, objective "
    << printf1("%.10g", result.cost) << ", " << result.iterations << " iterations, "
    << result.evaluations << " evaluations, " << printf1("%.3f", result.solveTime) << " s ("
    << printf1("%.3f", result.evaluationTime) << " s in pemo's evaluations)";
  if (result.rounds > 1) s << ", " << result.rounds << " rounds";
  s << "\n  worst normalized violation " << printf1("%.2e", v.worst()) << " on " << v.gridPoints
    << " grid points (position " << printf1("%.2e", v.position.value) << ", velocity "
    << printf1("%.2e", v.velocity.value) << ", torque " << printf1("%.2e", v.torque.value)
    << "; tolerance " << printf1("%.0e", tolerance) << ")\n"
    << "  optimality: " << result.solve.optimality.describe()
    << (result.solve.optimality.certified ? ", certified" : ", NOT certified") << "\n";
  if (!result.solve.message.empty()) s << "  " << result.solve.message << "\n";
  s << "  wrote " << outputs.dir << "/{summary.json, trajectory.csv}, " << outputs.figures.size()
    << " figures in " << outputs.dir << "/figures";
  return s.str();
}

}  // namespace pemo::app
