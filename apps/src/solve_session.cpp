#include "solve_session.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "animation_page.hpp"
#include "figures.hpp"
#include "mesh_files.hpp"
#include "pemo/core/error.hpp"
#include "pemo/core/result_stage.hpp"
#include "pemo/tasks/task_links.hpp"
#include "run_control.hpp"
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
  options.onIteration = [&log, every](const solvers::IterationInfo& info) {
    testSignalAt("solve");
    testStallAt(info.iteration);
    if (interruptSignal() != 0) return false;
    if (every > 0 && info.iteration % every == 0) {
      char line[160];
      std::snprintf(line, sizeof line, "iter %5d  objective %+.8e  violation %.2e  %.3f s",
                    info.iteration, info.objective, info.maxViolation, info.elapsed);
      log.progress(line);
    }
    return true;
  };
  return options;
}

void markInterrupted(tasks::TaskResult& result) {
  const int signal = interruptSignal();
  if (signal == 0 || result.solve.status != solvers::SolveStatus::UserStop) return;
  result.solve.status = solvers::SolveStatus::Interrupted;
  result.solve.message = "interrupted by " + signalName(signal) + "; the last iterate is kept";
}

// The joint values of the joint via points, at their solved times.
std::vector<JointMark> jointMarks(const tasks::TaskSpec& spec, const tasks::TaskResult& result) {
  std::vector<JointMark> marks;
  for (std::size_t v = 0; v < spec.viaPoints.size(); ++v) {
    const tasks::ViaPoint& via = spec.viaPoints[v];
    if (!via.isJoints()) continue;
    const double time = result.viaTimes(static_cast<Eigen::Index>(v));
    for (Eigen::Index j = 0; j < via.q.size(); ++j)
      if (!std::isnan(via.q(j)))
        marks.push_back({time * result.trajectory.finalTime(), static_cast<int>(j), via.q(j)});
  }
  return marks;
}

int denseGridPoints(const tasks::TaskSpec& spec) {
  return spec.verify.density * (spec.trajectory.samples - 1) + 1;
}

SolveOutputs writeSolveOutputs(const std::string& dir, const tasks::Task& task,
                               const tasks::TaskResult& result, Log& log, double figureDeadline,
                               const std::function<void(bool)>& committing) {
  SolveOutputs out;
  const auto joints = task.model.jointNames();
  const int rows = denseGridPoints(task.spec);
  std::vector<LinkPath> links;
  const auto taskLinks = tasks::taskLinks(task.model, task.spec);
  for (const auto& link : taskLinks) links.push_back({link.name, {}});
  // Jerk limits make the third derivative a limited quantity: it is written with the others.
  const bool jerk = task.spec.limits.jerk.array().isFinite().any();
  const auto columns = trajectoryColumns(joints, links, jerk).size();
  setActivity("sampling the dense grid (" + std::to_string(rows) + " points x " +
              std::to_string(columns) + " columns)");
  out.samples = tasks::sampleSolution(task.model, result.trajectory, rows);
  setActivity("formatting trajectory.csv (" + std::to_string(rows) + " rows x " +
              std::to_string(columns) + " columns)");
  // The files of the result; summary.json comes last, once the figures are known.
  std::vector<OutputFile> files;
  for (std::size_t l = 0; l < links.size(); ++l)
    links[l].position = tasks::linkPositions(task.model, taskLinks[l], out.samples.q);
  files.push_back({"trajectory.csv", trajectoryCsv(out.samples, joints, links, jerk)});
  setActivity("drawing animation.html");
  files.push_back(
      {"animation.html",
       animationPage({task.model, result.trajectory, task.spec.limits.effort, task.spec.urdf,
                      task.spec.name + " (" + task.spec.solver + ")", packageRoots({})},
                     log)});
  auto scripts = solutionFigures(joints, task.spec.limits, joints.front(), "../trajectory.csv",
                                 figureDecimation(rows), jointMarks(task.spec, result));
  for (auto& script :
       taskSpaceFigures(task.spec, joints, taskLinks, "../trajectory.csv", figureDecimation(rows)))
    scripts.push_back(std::move(script));
  for (const auto& script : scripts)
    files.push_back({"figures/" + script.stem + ".gp", script.script});

  setActivity("writing " + dir);
  // A signal before the write began was the solve's; only one that arrives now abandons it.
  const bool solveInterrupted = interruptSignal() != 0;
  const auto checkSignal = [&] {
    if (!solveInterrupted) throwIfInterrupted(dir);
  };
  ResultStage stage(dir, newRunId(), [&](bool first) {
    if (first) log.info("waiting: another pemo is writing " + dir);
    checkSignal();
  });
  out.dir = dir;
  out.runId = stage.runId();
  stage.createFolder("figures");
  for (const auto& file : files) {
    stage.write(file.name, file.content);
    out.files.push_back((fs::path(dir) / file.name).string());
    testSignalAt("write");
    checkSignal();
  }

  RenderLimits limits;
  limits.timeoutSeconds = std::isfinite(figureDeadline) ? figureDeadline - runElapsed() : 60.0;
  limits.writeScripts = false;
  limits.shownDir = (fs::path(dir) / "figures").string();
  const auto drawStart = std::chrono::steady_clock::now();
  limits.stop = [&] {
    // The test signal comes once gnuplot has surely started, so that it is gnuplot that ends.
    if (std::chrono::steady_clock::now() - drawStart > std::chrono::milliseconds(300))
      testSignalAt("figures");
    return !solveInterrupted && interruptSignal() != 0;
  };
  const auto figures = renderFigures(stage.path("figures"), scripts, log, limits);
  checkSignal();
  for (const auto& svg : figures.made) {
    const auto name = fs::path(svg).filename().string();
    stage.adopt("figures/" + name);
    out.files.push_back((fs::path(dir) / "figures" / name).string());
    out.figures.push_back(name);
  }
  out.missingFigures = figures.missing;

  auto summary = summaryJson(task, result);
  summary["run_id"] = out.runId;
  summary["trajectory_csv"] = {{"rows", out.samples.numPoints()}, {"columns", columns}};
  summary["figures"] = {{"drawn", out.figures},
                        {"missing", figures.missing},
                        {"reason", figures.missing.empty() ? Json(nullptr) : Json(figures.reason)}};
  stage.write("summary.json",
              summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  out.files.push_back((fs::path(dir) / "summary.json").string());
  checkSignal();
  if (committing) committing(true);
  testCommitDelay();
  stage.commit();
  if (committing) committing(false);
  out.files.push_back((fs::path(dir) / ResultStage::kManifest).string());
  setActivity("finishing");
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
    << " grid points and " << v.peaksSearched << " maxima between them (position "
    << printf1("%.2e", v.position.value) << ", velocity " << printf1("%.2e", v.velocity.value)
    << ", torque " << printf1("%.2e", v.torque.value) << "; tolerance "
    << printf1("%.0e", tolerance) << ")\n"
    << "  optimality: " << result.solve.optimality.describe()
    << (result.solve.optimality.certified ? ", certified" : ", NOT certified") << "\n";
  if (!result.solve.message.empty()) s << "  " << result.solve.message << "\n";
  if (!result.starts.empty()) {
    int succeeded = 0;
    for (const auto& start : result.starts) succeeded += start.success ? 1 : 0;
    s << "  best of " << result.starts.size() << " starts: start " << result.bestStart << " ("
      << succeeded << " succeeded; every start in summary.json)\n";
  }
  s << "  wrote " << outputs.dir << "/{summary.json, trajectory.csv}, " << outputs.figures.size()
    << " figures in " << outputs.dir << "/figures";
  return s.str();
}

}  // namespace pemo::app
