#include "pemo/tasks/task.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "pemo/core/error.hpp"
#include "pemo/solvers/registry.hpp"
#include "pemo/tasks/cost_plugin_model.hpp"
#include "pemo/tasks/point_to_point.hpp"
#include "pemo/tasks/problem_file.hpp"
#include "pemo/tasks/solution_samples.hpp"

namespace pemo::tasks {

Task loadTask(const std::string& path, const std::vector<std::string>& overrides,
              PluginSearchPaths plugins) {
  ParsedProblem parsed = parseProblemFile(path, overrides);
  plugins.problemDir = std::filesystem::absolute(path).parent_path().string();
  Task task{std::move(parsed.model), std::move(parsed.spec), nullptr};
  try {
    task.cost = loadCost(task.spec.cost.plugin, plugins, task.spec.cost.parametersJson,
                         costModelInfo(task.model));
  } catch (const PluginError& e) {
    throw PluginError(path + ": cost.plugin: " + e.what());
  }
  return task;
}

namespace {

/// The new constraint samples for one refinement round: every dense-grid time inside each base
/// sample interval that holds a violation, not only the violated times. An optimizer exploits
/// the gaps that remain next to a single added sample, so adding one time at a time chased the
/// violation around an interval for many rounds (vertical torque: 9 rounds, still violated);
/// once an interval's grid is constrained, its grid points cannot be violated again.
std::vector<double> refinementTaus(const std::vector<double>& violated, const Eigen::VectorXd& taus,
                                   int samples, int density) {
  const int intervals = samples - 1;
  const double gridPoints = static_cast<double>(density) * intervals;
  const auto known = [&](double tau) { return (taus.array() - tau).abs().minCoeff() < 1e-12; };
  std::vector<int> touched;
  for (const double tau : violated) {
    if (known(tau)) continue;
    touched.push_back(std::min(intervals - 1, static_cast<int>(tau * intervals)));
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  std::vector<double> added;
  for (const int interval : touched)
    for (int g = interval * density + 1; g < (interval + 1) * density; ++g) {
      const double tau = g / gridPoints;
      if (!known(tau)) added.push_back(tau);
    }
  return added;
}

}  // namespace

bool TaskResult::success(double tolerance) const {
  return solve.success() && verification.worst() <= tolerance;
}

TaskResult solveTask(Task& task, const solvers::SolverOptions& options, Log& log) {
  const TaskSpec& spec = task.spec;
  auto solver = solvers::makeSolver(spec.solver);
  solver->checkOptions(options);
  const int K = spec.trajectory.samples;
  const int densePoints = spec.verify.density * (K - 1) + 1;

  std::vector<double> extra;
  PointToPointProblem first(task.model, spec, *task.cost, extra);
  TaskResult result{{},
                    first.trajectory(first.initialGuess()),
                    first.trajectory(first.initialGuess()),
                    {},
                    0.0,
                    0,
                    0,
                    0,
                    0,
                    0.0,
                    0.0};
  Eigen::VectorXd x = first.initialGuess();
  for (int round = 0;; ++round) {
    PointToPointProblem problem(task.model, spec, *task.cost, extra);
    problem.setInitialGuess(x);
    result.solve = solver->solve(problem, options);
    result.rounds = round + 1;
    result.constraintSamples = static_cast<int>(problem.sampleTaus().size());
    result.iterations += result.solve.iterations;
    result.evaluations +=
        result.solve.evaluations.valueCalls + result.solve.evaluations.derivativeCalls;
    result.solveTime += result.solve.wallTime;
    result.evaluationTime += problem.evaluationTime();
    result.cost = result.solve.objective / problem.objectiveScale();
    result.trajectory = problem.trajectory(result.solve.x);
    result.verification = verify(sampleSolution(task.model, result.trajectory, densePoints),
                                 spec.limits, spec.verify.tolerance);
    const double worst = result.verification.worst();
    if (!spec.verify.refine || !result.solve.success() || worst <= spec.verify.tolerance ||
        round >= spec.verify.maxRounds || result.verification.violatedTaus.empty())
      break;
    // Violations at times that are already samples cannot be fixed by sampling again.
    const auto added = refinementTaus(result.verification.violatedTaus, problem.sampleTaus(), K,
                                      spec.verify.density);
    if (added.empty()) break;
    std::ostringstream note;
    note << "refine: worst violation " << worst << " on the dense grid; adding " << added.size()
         << " samples (round " << round + 2 << ")";
    log.info(note.str());
    extra.insert(extra.end(), added.begin(), added.end());
    x = result.solve.x;
  }
  return result;
}

}  // namespace pemo::tasks
