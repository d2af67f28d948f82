#pragma once

#include <chrono>
#include <exception>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/solvers/nlp_problem.hpp"
#include "pemo/solvers/optimality.hpp"
#include "pemo/solvers/solve_result.hpp"
#include "pemo/solvers/solver_options.hpp"

namespace pemo::solvers {

/// Why an Evaluator asked the backend to stop.
enum class StopReason {
  None,
  NonFinite,  ///< an evaluation produced NaN or Inf
  Exception,  ///< an evaluation hook threw
  UserStop,   ///< the iteration callback returned false
  TimeLimit,  ///< the wall-time limit was reached
  Certified,  ///< setStopWhenCertified: pemo's certificate holds at a feasible iterate
};

/// The only way a backend reaches an NlpProblem. It holds the problem's structure (read once),
/// caches values and derivatives per x (so f, grad f, c and J requested separately at one x cost
/// one call of each hook), counts requests, checks every output for NaN/Inf, captures hook
/// exceptions, and runs the iteration callback and the wall-time limit. Once a stop reason is
/// set, every evaluation returns false without calling the problem again, so a backend that
/// ignores one failure cannot loop on hooks. All buffers are allocated in the constructor.
class Evaluator {
 public:
  /// Reads sizes, bounds, structure and x0 from `problem` (which the caller has validated).
  Evaluator(NlpProblem& problem, const SolverOptions& options);

  int numVariables() const { return n_; }
  int numConstraints() const { return m_; }
  int jacobianNonzeros() const { return static_cast<int>(jacobian_.size()); }
  int hessianNonzeros() const { return static_cast<int>(hessian_.size()); }
  bool hasHessian() const { return hasHessian_; }
  const Eigen::VectorXd& variableLower() const { return xLower_; }
  const Eigen::VectorXd& variableUpper() const { return xUpper_; }
  const Eigen::VectorXd& constraintLower() const { return cLower_; }
  const Eigen::VectorXd& constraintUpper() const { return cUpper_; }
  const Eigen::VectorXd& initialGuess() const { return x0_; }
  /// Makes x (size n) the initial guess of the next backend run, for a restart; counts, caches
  /// and the clock carry on.
  void restartFrom(const Eigen::VectorXd& x) { x0_ = x; }
  /// While on, iterationDone() stops the backend (StopReason::Certified) at the first iterate
  /// that is feasible to the constraint tolerance and that pemo's certificate holds at with
  /// least-squares multipliers, and keeps it (certifiedPoint()). Solver::solve turns it on for
  /// its restarts and the fallback after them: their tightened tolerance only serves to get past
  /// the certificate, and a backend that stopped just short of it would otherwise run on to the
  /// tighter tolerance. Every iteration is checked: a budget in time would make which iterate
  /// is kept depend on the machine's speed.
  void setStopWhenCertified(bool on) { stopWhenCertified_ = on; }
  /// The iterate a Certified stop kept (size n).
  const Eigen::VectorXd& certifiedPoint() const { return certifiedX_; }
  const std::vector<SparseEntry>& jacobianStructure() const { return jacobian_; }
  const std::vector<SparseEntry>& hessianStructure() const { return hessian_; }

  /// Each writes the requested quantity for x (n values) into the output array (f; n; m; nnz;
  /// Hessian nnz) and returns true, or returns false when the solve must stop (stopReason()).
  bool objective(const double* x, double& f);
  bool gradient(const double* x, double* grad);
  bool constraints(const double* x, double* c);
  bool jacobianValues(const double* x, double* values);
  bool hessianValues(const double* x, double objFactor, const double* lambda, double* values);

  /// Reports a finished iteration to SolverOptions::onIteration with f and the violation at the
  /// latest evaluated point, then checks the wall-time limit. False: stop (stopReason() says why).
  bool iterationDone(int iteration);
  /// Sets StopReason::TimeLimit and returns true when maxWallTime has passed.
  bool timeLimitReached();
  /// Seconds since construction, or since restartClock().
  double elapsed() const;
  /// Starts elapsed() (and the wall-time limit) anew: a backend that first waits for a lock
  /// (Ipopt, one solve at a time) calls it once it holds the lock, so that the wait is neither
  /// reported as solve time nor counted against maxWallTime.
  void restartClock() { start_ = std::chrono::steady_clock::now(); }

  StopReason stopReason() const { return stop_; }
  /// One line on why the solve stopped, naming the function ("objective", "gradient",
  /// "constraints", "jacobian", "hessian") for NaN/Inf and exceptions.
  const std::string& stopMessage() const { return stopMessage_; }
  /// The exception a hook threw, if stopReason() == Exception.
  std::exception_ptr exception() const { return exception_; }

  /// The max violation (as maxViolation()) at the initial guess, evaluated through the value
  /// cache (a backend's first evaluation there is then served from it); false when the values
  /// there cannot be evaluated (stopReason() says why).
  bool initialViolation(double& violation);

  /// Absolute max violation of the variable bounds by x and of the constraint bounds by c.
  double maxViolation(const Eigen::VectorXd& x, const Eigen::VectorXd& c) const;

  /// The last point at which f and c were finite, with f and the max violation there (kept
  /// without allocating); false when no evaluation has succeeded yet.
  bool lastFinitePoint(Eigen::VectorXd& x, double& f, double& violation) const;

  /// f, c and their max violation at x evaluated after the backend returned, ignoring the stop
  /// latch (the values may be non-finite). Exceptions from the hook propagate.
  void finalValues(const Eigen::VectorXd& x, double& f, double& violation);

  /// f, c, ∇f and the Jacobian at x (after finalValues(x)) for the optimality certificate,
  /// ignoring the stop latch and served from the caches when they hold x. False when a value is
  /// not finite. Exceptions from the hooks propagate.
  bool finalPoint(const Eigen::VectorXd& x, KktPoint& point);

  const EvaluationCounts& counts() const { return counts_; }

 private:
  bool ensureValues(const double* x);
  bool ensureDerivatives(const double* x);
  bool fail(StopReason reason, std::string message);
  bool allFinite(const Eigen::VectorXd& v, const char* what);
  bool certifiedHere();
  // x, bounds, c, ∇f and J from the caches (which hold one point) into `point`; f is the caller's.
  void copyCachedPoint(KktPoint& point) const;

  NlpProblem& problem_;
  const SolverOptions& options_;
  int n_;
  int m_;
  bool hasHessian_;
  Eigen::VectorXd xLower_, xUpper_, cLower_, cUpper_, x0_;
  std::vector<SparseEntry> jacobian_;
  std::vector<SparseEntry> hessian_;

  // Value cache (f, c at xValues_) and derivative cache (grad, J at xDerivatives_).
  Eigen::VectorXd xValues_, xDerivatives_, xHessian_;
  bool valuesValid_ = false;
  bool derivativesValid_ = false;
  double f_ = 0.0;
  Eigen::VectorXd c_, grad_, jac_, lambda_, hess_;

  // Copy of the last finite values: after a failed evaluation the backends hand back x0, their
  // best point or the failed trial point, and the hook may fail again if asked.
  Eigen::VectorXd finiteX_, finiteC_;
  double finiteF_ = 0.0;
  bool hasFinite_ = false;

  bool stopWhenCertified_ = false;
  KktPoint kkt_;
  Eigen::VectorXd certifiedX_;

  EvaluationCounts counts_;
  StopReason stop_ = StopReason::None;
  std::string stopMessage_;
  std::exception_ptr exception_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace pemo::solvers
