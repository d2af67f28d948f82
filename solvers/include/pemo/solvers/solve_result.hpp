#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/solvers/optimality.hpp"

namespace pemo::solvers {

/// Why a solve ended, the same vocabulary for every backend (see docs/solvers.md for the map).
enum class SolveStatus {
  Solved,      ///< converged; pemo confirmed feasibility and certified first-order optimality
  Acceptable,  ///< converged to looser tolerances; feasible and certified by pemo's checks
  /// The backend reported success at a feasible point that pemo's KKT check does not certify
  /// (e.g. SLSQP stopping on a small change of f away from a stationary point).
  NotOptimal,
  IterationLimit,   ///< maxIterations reached
  TimeLimit,        ///< maxWallTime reached
  Infeasible,       ///< no feasible point found (or the backend's "solved" point is infeasible)
  NumericalError,   ///< NaN/Inf in an evaluation, or the backend failed numerically
  EvaluationError,  ///< an evaluation threw a pemo::Error (e.g. a cost plugin failed)
  UserStop,         ///< the iteration callback returned false
  Interrupted,      ///< the callback stopped the solve for a SIGINT/SIGTERM (set by the caller)
  InvalidProblem,   ///< the problem was rejected before or by the backend
};

/// "solved", "acceptable", "not_optimal", "iteration_limit", "time_limit", "infeasible",
/// "numerical_error", "evaluation_error", "user_stop", "interrupted", "invalid_problem".
const char* toString(SolveStatus status);

/// How often the backend asked for each quantity, and how often the problem's hooks actually
/// ran (the difference is what the per-x cache saved).
struct EvaluationCounts {
  int objective = 0;        ///< requests for f
  int gradient = 0;         ///< requests for grad f
  int constraints = 0;      ///< requests for c
  int jacobian = 0;         ///< requests for the Jacobian values
  int hessian = 0;          ///< calls of evalHessian
  int valueCalls = 0;       ///< calls of NlpProblem::evalValues
  int derivativeCalls = 0;  ///< calls of NlpProblem::evalDerivatives
};

/// One restart of a backend from a feasible point it stopped at without a certificate.
struct Restart {
  double tolerance = 0.0;  ///< the restart's SolverOptions::tolerance
  std::string before;      ///< Optimality::failure() at the stop it started from
  std::string status;      ///< toString() of the restart's status
  std::string after;       ///< Optimality::describe() at its end
  int iterations = 0;      ///< of the restart alone
  /// What else it changed: "" for a restart from the stop, else the backend's fallback from
  /// the initial guess (Solver::doFallback), e.g. "from the initial guess, unscaled".
  std::string variant;
};

/// Outcome of Solver::solve().
struct SolveResult {
  SolveStatus status = SolveStatus::InvalidProblem;
  std::string solver;          ///< backend name, e.g. "slsqp"
  int backendCode = 0;         ///< the backend's raw return code
  std::string backendMessage;  ///< the backend's name for that code
  std::string message;         ///< pemo's one-line explanation (which function gave NaN, ...)
  /// Final point, size n (x0 when the backend never ran). When an evaluation failed (NaN,
  /// exception) it is the last point whose objective and constraints were finite.
  Eigen::VectorXd x;
  /// Multipliers at x, when the backend reports them (Ipopt); empty for backends without a
  /// multiplier API (NLopt) and whenever x is not the backend's final point (a failed evaluation,
  /// a rejected problem). The convention is pemo's, the same for every backend: at a KKT point
  ///
  ///     ∇f(x) + J(x)ᵀ λ + z = 0,
  ///
  /// λ_j > 0 when row j is held at its upper bound cUpper_j, λ_j < 0 at its lower bound, 0 when
  /// the row is inactive (this λ is the one NlpProblem::evalHessian() weights ∇²c_j with), and
  /// z_i > 0 at x_i's upper bound, z_i < 0 at its lower bound. Units: f per unit of c_j, of x_i.
  Eigen::VectorXd constraintMultipliers;  ///< λ, size m
  Eigen::VectorXd boundMultipliers;       ///< z, size n
  double objective = 0.0;                 ///< f(x), re-evaluated by pemo
  double maxViolation = 0.0;              ///< absolute max violation of bounds and constraints at x
  int iterations = 0;                     ///< backend iterations (NLopt: objective evaluations)
  EvaluationCounts evaluations;
  double wallTime = 0.0;  ///< [s]
  /// pemo's KKT check at x (Solver::solve runs it whenever x was evaluated without a failure;
  /// multipliers None otherwise). A success requires optimality.certified.
  Optimality optimality;
  /// Restarts made after early stops (SolverOptions::restarts), in order. The result is the
  /// last restart's unless that one ended worse than NotOptimal; iterations, evaluations and
  /// wallTime include all of them.
  std::vector<Restart> restarts;

  /// Solved or Acceptable.
  bool success() const {
    return status == SolveStatus::Solved || status == SolveStatus::Acceptable;
  }
};

/// A starting point for the multipliers of a solve, in SolveResult's sign convention, typically
/// those of a previous solve of a similar problem (the primal start is the problem's
/// initialGuess()). Both vectors empty: no dual start. Backends that cannot start from given
/// multipliers (NLopt) ignore it; Ipopt warm-starts its interior point from it.
struct DualStart {
  Eigen::VectorXd constraintMultipliers;  ///< λ, size m
  Eigen::VectorXd boundMultipliers;       ///< z, size n

  bool empty() const { return constraintMultipliers.size() == 0 && boundMultipliers.size() == 0; }
};

}  // namespace pemo::solvers
