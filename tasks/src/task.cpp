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
    const Eigen::VectorXd& taus = problem.sampleTaus();
    const auto known = [&](double tau) { return (taus.array() - tau).abs().minCoeff() < 1e-12; };
    if (std::all_of(result.verification.violatedTaus.begin(),
                    result.verification.violatedTaus.end(), known))
      break;
    std::ostringstream note;
    note << "refine: worst violation " << worst << " on the dense grid; adding "
         << result.verification.violatedTaus.size() << " samples (round " << round + 2 << ")";
    log.info(note.str());
    extra.insert(extra.end(), result.verification.violatedTaus.begin(),
                 result.verification.violatedTaus.end());
    x = result.solve.x;
  }
  return result;
}

}  // namespace pemo::tasks
