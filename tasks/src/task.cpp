#include "pemo/tasks/task.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

#include "pemo/core/error.hpp"
#include "pemo/solvers/registry.hpp"
#include "pemo/tasks/cost_plugin_model.hpp"
#include "pemo/tasks/point_to_point.hpp"
#include "pemo/tasks/problem_file.hpp"
#include "pemo/tasks/stopped_solve.hpp"

namespace pemo::tasks {

Task loadTask(const std::string& path, const std::vector<std::string>& overrides,
              PluginSearchPaths plugins) {
  return loadParsedTask(parseProblemFile(path, overrides), path, std::move(plugins));
}

Task loadParsedTask(ParsedProblem&& parsed, const std::string& path, PluginSearchPaths plugins) {
  plugins.problemDir = std::filesystem::absolute(path).parent_path().string();
  Task task{std::move(parsed.model), std::move(parsed.spec), nullptr};
  std::shared_ptr<const CostLibrary> library;
  try {
    library = CostLibrary::load(findCostPluginOrThrow(task.spec.cost.plugin, plugins));
  } catch (const PluginError& e) {
    throw PluginError(path + ": cost.plugin: " + e.what());
  }
  // A declaring plugin gets its parameters checked here, with the file's lines, and its
  // defaults filled in; the spec keeps what the plugin was created with.
  if (library->declaresParameters())
    task.spec.cost.parametersJson =
        checkCostParameters(library->name(), library->parameters(), task.spec.cost.parametersJson,
                            task.spec.cost.where);
  try {
    task.cost =
        CostInstance::create(library, task.spec.cost.parametersJson,
                             costModelInfo(task.model, &task.spec.limits), &task.spec.cost.where);
  } catch (const PluginError& e) {
    throw PluginError(path + ": cost.plugin: " + e.what());
  }
  return task;
}

namespace {

/// The rows of one refinement round. A violated limit of one joint is constrained on a finer
/// grid where it was violated: the base sample interval around the violation gets that limit at
/// all of its dense-grid times; where those are constrained already (the violation lies between
/// them, found by verification's search between grid points), the dense interval around it gets
/// a grid `density` times finer, and so on down to kFinestLevel. Adding only the violated times
/// let an optimizer move the violation around the interval, round after round (vertical torque:
/// 9 rounds, still violated); a filled grid cannot be violated at its points again, and what rises
/// between them shrinks with the square of their spacing. Other limits and joints stay unsampled
/// there, which keeps the row count, and with it SLSQP's time per iteration, down.
std::vector<RefinementRow> refinementRows(const std::vector<GridViolation>& violations,
                                          const PointToPointProblem& problem, int samples,
                                          int density) {
  constexpr int kFinestLevel = 3;  // the base interval split density³ times
  std::vector<RefinementRow> added;
  const auto known = [&](double tau, LimitKind kind, int joint) {
    return problem.constrains(tau, kind, joint) ||
           std::any_of(added.begin(), added.end(), [&](const RefinementRow& r) {
             return r.kind == kind && r.joint == joint && std::abs(r.tau - tau) < 1e-12;
           });
  };
  for (const auto& v : violations) {
    // A limit the spec does not sample (e.g. velocity bounded by its hull) cannot be refined.
    if (!problem.samplesLimit(v.kind, v.joint)) continue;
    double coarse = samples - 1;  // intervals per unit of normalized time at the level above
    for (int level = 1; level <= kFinestLevel; ++level, coarse *= density) {
      const double interval = std::min(std::floor(v.tau * coarse), coarse - 1.0);
      const double fine = coarse * density;
      std::vector<double> missing;
      for (int g = 1; g < density; ++g) {
        const double tau = (interval * density + g) / fine;
        if (!known(tau, v.kind, v.joint)) missing.push_back(tau);
      }
      if (missing.empty()) continue;  // filled already: the violation lies between its points
      for (double tau : missing) added.push_back({tau, v.kind, v.joint});
      break;
    }
  }
  return added;
}

std::string shortNumber(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

}  // namespace

Task copyTask(const Task& task) {
  return {task.model, task.spec,
          task.cost->recreate(task.spec.cost.parametersJson,
                              costModelInfo(task.model, &task.spec.limits))};
}

bool TaskResult::success(double tolerance) const {
  return solve.success() && verification.worst() <= tolerance;
}

TaskResult solveTask(Task& task, const solvers::SolverOptions& options, Log& log) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const TaskSpec& spec = task.spec;
  auto solver = solvers::makeSolver(spec.solver);
  solver->checkOptions(options);
  const int K = spec.trajectory.samples;

  std::vector<RefinementRow> extra;
  PointToPointProblem first(task.model, spec, *task.cost, extra);
  const auto guess = first.trajectory(first.initialGuess());
  TaskResult result{{}, guess, guess, {}, 0.0, 0, 0, 0, 0, 0.0, 0.0, {}, 0, {}, {}};
  Eigen::VectorXd x = first.initialGuess();
  // The previous round's problem, kept to carry its multipliers over to the next round's rows.
  std::unique_ptr<PointToPointProblem> previous;
  for (int round = 0;; ++round) {
    auto owned = std::make_unique<PointToPointProblem>(task.model, spec, *task.cost, extra);
    PointToPointProblem& problem = *owned;
    problem.setInitialGuess(x);
    // A round restarts from the previous solution; with its multipliers too (a backend that
    // reports them), an interior-point backend need not find its way back from the central
    // path. The variables are the same every round, so the bound multipliers carry over as is.
    // A backend without multipliers of its own (NLopt) gets the certificate's.
    solvers::DualStart dual;
    const solvers::SolveResult& last = result.solve;
    const bool own = last.constraintMultipliers.size() > 0;
    const Eigen::VectorXd& lambda =
        own ? last.constraintMultipliers : last.optimality.constraintMultipliers;
    if (previous && lambda.size() > 0) {
      dual.constraintMultipliers = problem.multipliersFrom(*previous, lambda);
      dual.boundMultipliers = own ? last.boundMultipliers : last.optimality.boundMultipliers;
    }
    // Set-up, every round and its verification share one wall-time budget.
    solvers::SolverOptions roundOptions = options;
    if (std::isfinite(options.maxWallTime))
      roundOptions.maxWallTime = std::max(1e-3, options.maxWallTime - elapsed());
    result.solve = solver->solve(problem, roundOptions, dual);
    for (const auto& restart : result.solve.restarts) {
      log.info("continue: round " + std::to_string(round + 1) + " stopped at a point not shown " +
               "optimal (" + restart.before + "); " +
               (restart.variant.empty()
                    ? "restarted " + spec.solver + " from it"
                    : "solved again with " + spec.solver + " " + restart.variant) +
               " with tolerance " + shortNumber(restart.tolerance) + ": " + restart.status +
               " after " + std::to_string(restart.iterations) + " iterations, " + restart.after);
      result.continuations.push_back({round + 1, restart});
    }
    result.rounds = round + 1;
    result.constraintSamples = static_cast<int>(problem.sampleTaus().size());
    result.iterations += result.solve.iterations;
    result.evaluations +=
        result.solve.evaluations.valueCalls + result.solve.evaluations.derivativeCalls;
    result.solveTime += result.solve.wallTime;
    result.evaluationTime += problem.evaluationTime();
    result.cost = result.solve.objective / problem.objectiveScale();
    result.trajectory = problem.trajectory(result.solve.x);
    result.viaTimes = problem.viaTimes(result.solve.x);
    result.verification = verifyTrajectory(task, result.trajectory);
    const double worst = result.verification.worst();
    if (!spec.verify.refine || !result.solve.success() || worst <= spec.verify.tolerance ||
        round >= spec.verify.maxRounds || result.verification.violations.empty())
      break;
    if (elapsed() >= options.maxWallTime) {  // a refinement round is due but there is no time
      result.solve.status = solvers::SolveStatus::TimeLimit;
      result.solve.message = "wall-time limit of " + std::to_string(options.maxWallTime) +
                             " s reached before refinement round " + std::to_string(round + 2);
      break;
    }
    const auto added =
        refinementRows(result.verification.violations, problem, K, spec.verify.density);
    if (added.empty()) break;
    std::ostringstream note;
    note << "refine: worst violation " << worst
         << " on the dense grid or between its points; adding " << added.size() << " rows (round "
         << round + 2 << ")";
    log.info(note.str());
    extra.insert(extra.end(), added.begin(), added.end());
    x = result.solve.x;
    previous = std::move(owned);
  }
  return result;
}

}  // namespace pemo::tasks
