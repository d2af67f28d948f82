#include "pemo/solvers/solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <sstream>
#include <string>

#include "pemo/core/error.hpp"
#include "pemo/solvers/evaluator.hpp"
#include "problem_check.hpp"

namespace pemo::solvers {

namespace {

bool startsWith(const std::string& text, const char* prefix) {
  return text.compare(0, std::strlen(prefix), prefix) == 0;
}

// A pemo::Error from a hook (a cost plugin that failed, a NaN it returned) belongs to this
// problem and ends the solve with a status; anything else is a bug and propagates.
bool isPemoError(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const Error&) {
    return true;
  } catch (...) {
    return false;
  }
}

void require(bool ok, const char* option, const std::string& what) {
  if (!ok) throw InputError(std::string("solver option '") + option + "' " + what);
}

// The backend's status is provisional: pemo's own evaluation at the final point decides
// feasibility, and the Evaluator's stop reason overrides whatever the backend made of the stop.
void settle(const Evaluator& evaluator, const SolverOptions& options, SolveResult& result) {
  switch (evaluator.stopReason()) {
    case StopReason::NonFinite:
      result.status = SolveStatus::NumericalError;
      result.message = evaluator.stopMessage();
      return;
    case StopReason::UserStop:
      result.status = SolveStatus::UserStop;
      result.message = evaluator.stopMessage();
      return;
    case StopReason::TimeLimit:
      result.status = SolveStatus::TimeLimit;
      result.message = evaluator.stopMessage();
      return;
    case StopReason::Exception:
      result.status = SolveStatus::EvaluationError;
      result.message = evaluator.stopMessage();
      return;
    case StopReason::Certified:
      result.status = SolveStatus::Solved;
      result.message = evaluator.stopMessage();
      return;
    case StopReason::None:
      break;
  }
  if (!std::isfinite(result.objective) || !std::isfinite(result.maxViolation)) {
    result.status = SolveStatus::NumericalError;
    result.message = "objective or constraints are not finite at the final point";
  } else if (result.success() && result.maxViolation > options.constraintTolerance) {
    std::ostringstream out;
    out << "backend reported '" << result.backendMessage << "' but the max violation "
        << result.maxViolation << " exceeds the constraint tolerance "
        << options.constraintTolerance;
    result.status = SolveStatus::Infeasible;
    result.message = out.str();
  }
}

// pemo's KKT check at the final point. A backend's success that it does not certify becomes
// NotOptimal, saying which condition fails and by how much.
void certify(Evaluator& evaluator, const SolverOptions& options, SolveResult& result) {
  if (result.maxViolation > options.constraintTolerance) {
    std::ostringstream why;
    why << "the point is infeasible (max violation " << result.maxViolation << " > "
        << options.constraintTolerance << ")";
    result.optimality.notChecked = why.str();
    return;
  }
  KktPoint point;
  try {
    if (!evaluator.finalPoint(result.x, point)) return;
  } catch (const Error& e) {
    result.status = SolveStatus::EvaluationError;
    result.message =
        std::string("evaluating the final point for the optimality check: ") + e.what();
    return;
  }
  OptimalityTolerances tolerances;
  tolerances.active = options.constraintTolerance;
  result.optimality =
      certifyOptimality(point, result.constraintMultipliers, result.boundMultipliers, tolerances);
  if (result.success() && !result.optimality.certified) {
    result.status = SolveStatus::NotOptimal;
    result.message = "backend reported '" + result.backendMessage +
                     "' at a feasible point that pemo does not certify as optimal: " +
                     result.optimality.failure();
  }
}

// Empty when `dual` is empty or fits the problem; otherwise one line saying what is wrong.
std::string findDualDefect(const DualStart& dual, int n, int m) {
  if (dual.empty()) return {};
  if (dual.constraintMultipliers.size() != m || dual.boundMultipliers.size() != n) {
    return "dual start: " + std::to_string(dual.constraintMultipliers.size()) + " constraint and " +
           std::to_string(dual.boundMultipliers.size()) + " bound multipliers, expected " +
           std::to_string(m) + " and " + std::to_string(n);
  }
  if (!dual.constraintMultipliers.allFinite() || !dual.boundMultipliers.allFinite())
    return "dual start: multipliers must be finite";
  return {};
}

}  // namespace

void Solver::checkOptions(const SolverOptions& options) const {
  require(std::isfinite(options.tolerance) && options.tolerance > 0, options::kTolerance,
          "must be a positive number");
  require(std::isfinite(options.constraintTolerance) && options.constraintTolerance > 0,
          options::kConstraintTolerance, "must be a positive number");
  require(options.maxIterations >= 1, options::kMaxIterations, "must be at least 1");
  require(options.maxWallTime > 0, options::kMaxWallTime, "must be positive (seconds)");
  require(options.printLevel >= 0 && options.printLevel <= 12, options::kPrintLevel,
          "must be in 0..12");
  require(options.restarts >= 0 && options.restarts <= 5, options::kRestarts, "must be in 0..5");
  for (const auto& [key, value] : options.backendOptions) {
    if (startsWith(key, doOptionPrefix())) {
      doCheckBackendOption(key.substr(std::strlen(doOptionPrefix())), value);
    } else if (!startsWith(key, options::kIpoptPrefix) && !startsWith(key, options::kNloptPrefix)) {
      throw InputError("unknown solver option '" + key + "' (backend options are named '" +
                       options::kIpoptPrefix + "<name>' or '" + options::kNloptPrefix + "<name>')");
    }
  }
  doCheckBackendCombination(options);
}

SolveResult Solver::solve(NlpProblem& problem, const SolverOptions& options,
                          const DualStart& dual) {
  checkOptions(options);
  SolveResult result;
  result.solver = name_;
  std::string defect = detail::findProblemDefect(problem);
  if (defect.empty())
    defect = findDualDefect(dual, problem.numVariables(), problem.numConstraints());
  if (!defect.empty()) {
    result.status = SolveStatus::InvalidProblem;
    result.message = defect;
    result.x = problem.numVariables() > 0 ? problem.initialGuess() : Eigen::VectorXd();
    return result;
  }

  Evaluator evaluator(problem, options);
  result.x = evaluator.initialGuess();
  if (!supportsEqualities()) {
    for (int j = 0; j < evaluator.numConstraints(); ++j) {
      if (evaluator.constraintLower()[j] == evaluator.constraintUpper()[j]) {
        result.status = SolveStatus::InvalidProblem;
        result.message =
            name_ + " does not support equality constraints (row " + std::to_string(j) + ")";
        return result;
      }
    }
  }

  const Eigen::VectorXd start = evaluator.initialGuess();
  run(evaluator, options, dual, result);
  continueAfterEarlyStop(evaluator, options, result);
  // A backend may know another way in when it stalled through every restart: it gets one
  // attempt from the initial guess, kept only if pemo certifies it.
  SolverOptions other = options;
  const bool stalled = result.status == SolveStatus::NotOptimal && options.restarts > 0;
  const std::string variant = stalled ? doFallback(evaluator, other) : std::string();
  if (!variant.empty()) {
    Restart record;
    record.tolerance = other.tolerance;
    record.before = result.optimality.failure();
    record.variant = variant;
    evaluator.restartFrom(start);
    SolveResult again;
    again.solver = name_;
    again.x = start;
    run(evaluator, other, dual, again);
    continueAfterEarlyStop(evaluator, other, again);
    record.status = toString(again.status);
    record.after = again.optimality.describe();
    record.iterations = again.iterations;
    again.iterations += result.iterations;
    if (again.success()) {
      auto restarts = std::move(result.restarts);
      restarts.push_back(std::move(record));
      restarts.insert(restarts.end(), again.restarts.begin(), again.restarts.end());
      result = std::move(again);
      result.restarts = std::move(restarts);
    } else {
      result.iterations = again.iterations;
      result.evaluations = again.evaluations;
      result.wallTime = again.wallTime;
      result.restarts.push_back(std::move(record));
    }
  }
  return result;
}

void Solver::continueAfterEarlyStop(Evaluator& evaluator, const SolverOptions& options,
                                    SolveResult& result) {
  SolverOptions tighter = options;
  for (int restart = 0; restart < options.restarts && result.status == SolveStatus::NotOptimal;
       ++restart) {
    // NLopt's stopping tests watch the change of f and x, not stationarity: from the stop, a
    // fresh quasi-Newton matrix and a tighter tolerance let the backend run on.
    tighter.tolerance = std::max(kMinRestartTolerance, kRestartFactor * tighter.tolerance);
    Restart record;
    record.tolerance = tighter.tolerance;
    record.before = result.optimality.failure();
    evaluator.restartFrom(result.x);
    evaluator.setStopWhenCertified(true);
    // A backend without multipliers of its own (NLopt) continues from the certificate's.
    const bool own = result.constraintMultipliers.size() > 0;
    const Optimality& kkt = result.optimality;
    const DualStart again{own ? result.constraintMultipliers : kkt.constraintMultipliers,
                          own ? result.boundMultipliers : kkt.boundMultipliers};
    SolveResult next;
    next.solver = name_;
    next.x = result.x;
    run(evaluator, tighter, again, next);
    record.status = toString(next.status);
    record.after = next.optimality.describe();
    record.iterations = next.iterations;
    const bool usable = next.success() || next.status == SolveStatus::NotOptimal;
    if (usable) {
      next.iterations += result.iterations;
      next.restarts = std::move(result.restarts);
      result = std::move(next);
    } else {
      result.iterations += next.iterations;
      result.evaluations = next.evaluations;
      result.wallTime = next.wallTime;
    }
    result.restarts.push_back(std::move(record));
    if (!usable) break;
  }
}

void Solver::run(Evaluator& evaluator, const SolverOptions& options, const DualStart& dual,
                 SolveResult& result) {
  doSolve(evaluator, options, dual, result);
  const StopReason stop = evaluator.stopReason();
  if (stop == StopReason::Exception && !isPemoError(evaluator.exception()))
    std::rethrow_exception(evaluator.exception());
  if (result.x.size() != evaluator.numVariables()) {
    throw SolverError(name_ + ": backend returned a point of size " +
                      std::to_string(result.x.size()));
  }
  // After a failed evaluation the last finite point is the iterate worth reporting, and its
  // values are known, so no hook runs again (a failing plugin may fail at every point).
  const bool failed = stop == StopReason::Exception || stop == StopReason::NonFinite;
  const bool kept =
      failed && evaluator.lastFinitePoint(result.x, result.objective, result.maxViolation);
  if (kept) {
    // The backend's multipliers belong to its own final point, not to this one.
    result.constraintMultipliers.resize(0);
    result.boundMultipliers.resize(0);
  }
  if (stop == StopReason::Certified) {
    // The backend's own point and multipliers are past the iterate that was certified.
    result.x = evaluator.certifiedPoint();
    result.constraintMultipliers.resize(0);
    result.boundMultipliers.resize(0);
  }
  if (!kept && stop == StopReason::Exception) {
    result.objective = std::numeric_limits<double>::quiet_NaN();
    result.maxViolation = std::numeric_limits<double>::infinity();
  } else if (!kept) {
    evaluator.finalValues(result.x, result.objective, result.maxViolation);
  }
  settle(evaluator, options, result);
  if (!failed) certify(evaluator, options, result);
  result.evaluations = evaluator.counts();
  result.wallTime = evaluator.elapsed();
}

}  // namespace pemo::solvers
