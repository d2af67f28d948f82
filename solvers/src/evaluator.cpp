#include "pemo/solvers/evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

namespace pemo::solvers {

namespace {

// Exact equality on purpose: the cache must only serve the point it was computed at.
bool samePoint(const Eigen::VectorXd& cached, const double* x) {
  return cached.size() == 0 ||
         std::memcmp(cached.data(), x, sizeof(double) * static_cast<std::size_t>(cached.size())) ==
             0;
}

void load(Eigen::VectorXd& target, const double* x) {
  std::copy(x, x + target.size(), target.data());
}

}  // namespace

Evaluator::Evaluator(NlpProblem& problem, const SolverOptions& options)
    : problem_(problem),
      options_(options),
      n_(problem.numVariables()),
      m_(problem.numConstraints()),
      hasHessian_(problem.hasHessian()),
      xLower_(problem.variableLower()),
      xUpper_(problem.variableUpper()),
      cLower_(problem.constraintLower()),
      cUpper_(problem.constraintUpper()),
      x0_(problem.initialGuess()),
      jacobian_(problem.jacobianStructure()),
      start_(std::chrono::steady_clock::now()) {
  if (hasHessian_) hessian_ = problem.hessianStructure();
  xValues_.resize(n_);
  xDerivatives_.resize(n_);
  xHessian_.resize(n_);
  c_.resize(m_);
  finiteX_.resize(n_);
  finiteC_.resize(m_);
  grad_.resize(n_);
  jac_.resize(static_cast<Eigen::Index>(jacobian_.size()));
  lambda_.resize(m_);
  hess_.resize(static_cast<Eigen::Index>(hessian_.size()));
}

bool Evaluator::fail(StopReason reason, std::string message) {
  if (stop_ == StopReason::None) {
    stop_ = reason;
    stopMessage_ = std::move(message);
  }
  return false;
}

bool Evaluator::allFinite(const Eigen::VectorXd& v, const char* what) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      return fail(StopReason::NonFinite, std::string(what) + " returned " +
                                             (std::isnan(v[i]) ? "NaN" : "Inf") + " at entry " +
                                             std::to_string(i));
    }
  }
  return true;
}

bool Evaluator::ensureValues(const double* x) {
  if (stop_ != StopReason::None) return false;
  if (valuesValid_ && samePoint(xValues_, x)) return true;
  // Checked here too, not only per iteration: one Ipopt iteration (restoration, long line
  // search) can evaluate many times.
  if (timeLimitReached()) return false;
  valuesValid_ = false;
  load(xValues_, x);
  ++counts_.valueCalls;
  try {
    problem_.evalValues(xValues_, f_, c_);
  } catch (const std::exception& e) {
    exception_ = std::current_exception();
    return fail(StopReason::Exception, std::string("objective/constraints threw: ") + e.what());
  } catch (...) {
    exception_ = std::current_exception();
    return fail(StopReason::Exception, "objective/constraints threw a non-standard exception");
  }
  if (!std::isfinite(f_)) {
    return fail(StopReason::NonFinite,
                std::string("objective returned ") + (std::isnan(f_) ? "NaN" : "Inf"));
  }
  if (!allFinite(c_, "constraints")) return false;
  valuesValid_ = true;
  finiteX_ = xValues_;
  finiteC_ = c_;
  finiteF_ = f_;
  hasFinite_ = true;
  return true;
}

bool Evaluator::ensureDerivatives(const double* x) {
  if (stop_ != StopReason::None) return false;
  if (derivativesValid_ && samePoint(xDerivatives_, x)) return true;
  // Derivatives and the Hessian cost more than values: past the limit none is started.
  if (timeLimitReached()) return false;
  derivativesValid_ = false;
  load(xDerivatives_, x);
  ++counts_.derivativeCalls;
  try {
    problem_.evalDerivatives(xDerivatives_, grad_, jac_);
  } catch (const std::exception& e) {
    exception_ = std::current_exception();
    return fail(StopReason::Exception, std::string("gradient/jacobian threw: ") + e.what());
  } catch (...) {
    exception_ = std::current_exception();
    return fail(StopReason::Exception, "gradient/jacobian threw a non-standard exception");
  }
  if (!allFinite(grad_, "gradient") || !allFinite(jac_, "jacobian")) return false;
  derivativesValid_ = true;
  return true;
}

bool Evaluator::objective(const double* x, double& f) {
  ++counts_.objective;
  if (!ensureValues(x)) return false;
  f = f_;
  return true;
}

bool Evaluator::gradient(const double* x, double* grad) {
  ++counts_.gradient;
  if (!ensureDerivatives(x)) return false;
  std::copy(grad_.data(), grad_.data() + n_, grad);
  return true;
}

bool Evaluator::constraints(const double* x, double* c) {
  ++counts_.constraints;
  if (!ensureValues(x)) return false;
  std::copy(c_.data(), c_.data() + m_, c);
  return true;
}

bool Evaluator::jacobianValues(const double* x, double* values) {
  ++counts_.jacobian;
  if (!ensureDerivatives(x)) return false;
  std::copy(jac_.data(), jac_.data() + jac_.size(), values);
  return true;
}

bool Evaluator::hessianValues(const double* x, double objFactor, const double* lambda,
                              double* values) {
  if (stop_ != StopReason::None || timeLimitReached()) return false;
  ++counts_.hessian;
  load(xHessian_, x);
  load(lambda_, lambda);
  try {
    problem_.evalHessian(xHessian_, objFactor, lambda_, hess_);
  } catch (const std::exception& e) {
    exception_ = std::current_exception();
    return fail(StopReason::Exception, std::string("hessian threw: ") + e.what());
  } catch (...) {
    exception_ = std::current_exception();
    return fail(StopReason::Exception, "hessian threw a non-standard exception");
  }
  if (!allFinite(hess_, "hessian")) return false;
  std::copy(hess_.data(), hess_.data() + hess_.size(), values);
  return true;
}

double Evaluator::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool Evaluator::timeLimitReached() {
  if (elapsed() <= options_.maxWallTime) return false;
  fail(StopReason::TimeLimit,
       "wall-time limit of " + std::to_string(options_.maxWallTime) + " s reached");
  return true;
}

bool Evaluator::iterationDone(int iteration) {
  if (stop_ != StopReason::None) return false;
  if (options_.onIteration) {
    IterationInfo info;
    info.iteration = iteration;
    info.objective = valuesValid_ ? f_ : 0.0;
    info.maxViolation = valuesValid_ ? maxViolation(xValues_, c_) : 0.0;
    info.elapsed = elapsed();
    info.x = valuesValid_ ? &xValues_ : nullptr;
    bool proceed = false;
    try {
      proceed = options_.onIteration(info);
    } catch (...) {
      exception_ = std::current_exception();
      return fail(StopReason::Exception, "iteration callback threw");
    }
    if (!proceed) {
      return fail(StopReason::UserStop,
                  "stopped by the iteration callback at iteration " + std::to_string(iteration));
    }
  }
  if (stopWhenCertified_ && certifiedHere())
    return fail(StopReason::Certified, "stopped at iteration " + std::to_string(iteration) +
                                           ", a point pemo certifies as optimal");
  return !timeLimitReached();
}

bool Evaluator::certifiedHere() {
  if (!valuesValid_ || !derivativesValid_ || xValues_ != xDerivatives_) return false;
  if (maxViolation(xValues_, c_) > options_.constraintTolerance) return false;
  kkt_.f = f_;
  copyCachedPoint(kkt_);
  OptimalityTolerances tolerances;
  tolerances.active = options_.constraintTolerance;
  const bool certified = checkLeastSquares(kkt_, tolerances).certified;
  if (certified) certifiedX_ = xValues_;
  return certified;
}

bool Evaluator::initialViolation(double& violation) {
  if (!ensureValues(x0_.data())) return false;
  violation = maxViolation(xValues_, c_);
  return true;
}

double Evaluator::maxViolation(const Eigen::VectorXd& x, const Eigen::VectorXd& c) const {
  double worst = 0.0;
  for (int i = 0; i < n_; ++i) {
    worst = std::max({worst, xLower_[i] - x[i], x[i] - xUpper_[i]});
  }
  for (int j = 0; j < m_; ++j) {
    worst = std::max({worst, cLower_[j] - c[j], c[j] - cUpper_[j]});
  }
  return worst;
}

bool Evaluator::lastFinitePoint(Eigen::VectorXd& x, double& f, double& violation) const {
  if (!hasFinite_) return false;
  x = finiteX_;
  f = finiteF_;
  violation = maxViolation(finiteX_, finiteC_);
  return true;
}

void Evaluator::finalValues(const Eigen::VectorXd& x, double& f, double& violation) {
  if (!(valuesValid_ && samePoint(xValues_, x.data()))) {
    xValues_ = x;
    ++counts_.valueCalls;
    problem_.evalValues(xValues_, f_, c_);
    valuesValid_ = std::isfinite(f_) && c_.allFinite();
  }
  f = f_;
  violation = maxViolation(xValues_, c_);
  if (!std::isfinite(f_) || !c_.allFinite()) violation = std::numeric_limits<double>::infinity();
}

bool Evaluator::finalPoint(const Eigen::VectorXd& x, KktPoint& point) {
  double violation = 0.0;
  finalValues(x, point.f, violation);
  if (!valuesValid_) return false;
  if (!(derivativesValid_ && samePoint(xDerivatives_, x.data()))) {
    xDerivatives_ = x;
    ++counts_.derivativeCalls;
    problem_.evalDerivatives(xDerivatives_, grad_, jac_);
    derivativesValid_ = grad_.allFinite() && jac_.allFinite();
    if (!derivativesValid_) return false;
  }
  copyCachedPoint(point);
  return true;
}

void Evaluator::copyCachedPoint(KktPoint& point) const {
  point.x = xValues_;
  point.xLower = xLower_;
  point.xUpper = xUpper_;
  point.c = c_;
  point.cLower = cLower_;
  point.cUpper = cUpper_;
  point.gradient = grad_;
  point.entries = jacobian_;
  point.jacobian = jac_;
}

}  // namespace pemo::solvers
