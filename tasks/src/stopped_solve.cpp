#include "pemo/tasks/stopped_solve.hpp"

#include <cmath>
#include <limits>

#include "nlp/cost_term.hpp"
#include "nlp/sample_state.hpp"
#include "nlp/spline_variables.hpp"
#include "pemo/core/error.hpp"
#include "pemo/tasks/solution_samples.hpp"

namespace pemo::tasks {
namespace {

// J at x by one dynamics pass over the samples, values only: the state holds no derivative
// blocks (J x 3J per sample), which a large model could not afford twice.
double costAt(Task& task, const detail::SplineVariables& variables, const Eigen::VectorXd& x) {
  const int S = variables.numSamples();
  detail::SampleDynamics dynamics(task.model, variables, task.cost->wrenchJointIndices());
  detail::SampleState state = dynamics.makeState(false);
  detail::CostTerm cost(task.model, variables, task.spec, *task.cost);
  try {
    dynamics.begin(x, state);
    cost.begin(false);
    for (int k = 0; k < S; ++k) cost.add(k, state, dynamics.evaluate(k, false, state));
    return cost.end();
  } catch (const Error&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace

Verification verifyTrajectory(const Task& task, const spline::JointTrajectory& trajectory,
                              bool searchBetween) {
  const auto& spec = task.spec;
  MotionAt motionAt;
  if (searchBetween)
    motionAt = [&](const Eigen::VectorXd& t) {
      return sampleSolutionAt(task.model, trajectory, t);
    };
  const int densePoints = spec.verify.density * (spec.trajectory.samples - 1) + 1;
  const SolutionSamples dense = sampleSolution(task.model, trajectory, densePoints);
  auto verification = verify(dense, spec.limits, spec.verify.tolerance, motionAt);
  verifyWorkspace(task.model, spec, dense, spec.verify.tolerance, verification, motionAt);
  return verification;
}

TaskResult stoppedTaskResult(Task& task, const Eigen::VectorXd& x, solvers::SolveStatus status,
                             std::string message, int iterations, double elapsed) {
  const detail::SplineVariables variables(task.spec, {});
  const Eigen::VectorXd guess = variables.initial();
  if (x.size() != 0 && x.size() != guess.size())
    throw InputError("stoppedTaskResult: x has " + std::to_string(x.size()) +
                     " entries, the problem " + std::to_string(guess.size()) + " variables");
  const Eigen::VectorXd& at = x.size() != 0 ? x : guess;
  TaskResult result{{},
                    variables.trajectory(at),
                    variables.trajectory(guess),
                    {},
                    0.0,
                    1,
                    0,
                    0,
                    0,
                    0.0,
                    0.0,
                    {},
                    0,
                    {},
                    Eigen::VectorXd(static_cast<Eigen::Index>(task.spec.viaPoints.size()))};
  result.solve.status = status;
  result.solve.solver = task.spec.solver;
  result.solve.message = std::move(message);
  result.solve.x = at;
  variables.viaTimes(at, result.viaTimes);
  result.solve.iterations = iterations;
  result.solve.wallTime = elapsed;
  // The problem scales its objective by J at the guess (PointToPointProblem::objectiveScale).
  const double atGuess = costAt(task, variables, guess);
  const double scale = std::isfinite(atGuess) ? 1.0 / std::max(1.0, std::abs(atGuess)) : 1.0;
  result.cost = x.size() != 0 ? costAt(task, variables, x) : atGuess;
  result.solve.objective = scale * result.cost;
  result.solve.maxViolation = std::numeric_limits<double>::quiet_NaN();
  result.verification = verifyTrajectory(task, result.trajectory, false);
  result.constraintSamples = variables.numSamples();
  result.iterations = iterations;
  result.solveTime = elapsed;
  return result;
}

}  // namespace pemo::tasks
