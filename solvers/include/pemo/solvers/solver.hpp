#pragma once

#include <string>
#include <utility>
#include <vector>

#include "pemo/solvers/nlp_problem.hpp"
#include "pemo/solvers/solve_result.hpp"
#include "pemo/solvers/solver_options.hpp"

namespace pemo::solvers {

class Evaluator;

/// One backend-specific option a backend accepts through SolverOptions::backendOptions.
struct OptionInfo {
  std::string name;          ///< full key, e.g. "ipopt.mu_strategy"
  std::string type;          ///< "number", "integer" or "string"
  std::string defaultValue;  ///< as text
  std::string description;   ///< one line
};

/// A nonlinear-programming backend. solve() is the same for all of them: it checks options and
/// problem, runs the backend through an Evaluator (cache, counts, NaN checks, callbacks), then
/// re-evaluates the final point itself, so objective, violation and feasibility never depend on
/// the backend's word. Backends implement the private hooks only.
class Solver {
 public:
  virtual ~Solver() = default;
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  /// Registry name, e.g. "slsqp", "ipopt".
  const std::string& name() const { return name_; }

  /// Whether the backend handles equality rows (cLower == cUpper).
  bool supportsEqualities() const { return doSupportsEqualities(); }

  /// Backend-specific options accepted in SolverOptions::backendOptions.
  std::vector<OptionInfo> backendOptions() const { return doBackendOptions(); }

  /// Throws pemo::InputError naming the option when a common option is out of range, a key has
  /// no known prefix, or a key with this backend's prefix is unknown or has an invalid value.
  void checkOptions(const SolverOptions& options) const;

  /// Solves `problem` from its initial guess, and from the multipliers `dual` if the backend
  /// can use them (Ipopt; a non-empty `dual` must have sizes m and n and be finite, otherwise
  /// the status is InvalidProblem). Throws pemo::InputError for invalid options; an
  /// invalid problem (sizes, structure, bounds, x0) gives status InvalidProblem without running
  /// the backend; a pemo::Error thrown by an evaluation hook gives status EvaluationError with
  /// its message, any other exception from a hook is rethrown after the backend has returned.
  /// After a failed evaluation (exception, NaN) the result holds the last point whose values
  /// were finite. Backends that are not thread-safe (Ipopt) serialize themselves.
  SolveResult solve(NlpProblem& problem, const SolverOptions& options, const DualStart& dual = {});

  /// A restart's tolerance is the previous one times this, at least kMinRestartTolerance.
  static constexpr double kRestartFactor = 1e-4;
  static constexpr double kMinRestartTolerance = 1e-14;

 protected:
  explicit Solver(std::string name) : name_(std::move(name)) {}

 private:
  /// Prefix of this backend's pass-through keys ("ipopt." or "nlopt.").
  virtual const char* doOptionPrefix() const = 0;
  virtual bool doSupportsEqualities() const = 0;
  virtual std::vector<OptionInfo> doBackendOptions() const = 0;
  /// Check one pass-through option, `key` without the prefix; throw pemo::InputError if invalid.
  virtual void doCheckBackendOption(const std::string& key, const std::string& value) const = 0;
  /// Check what only several pass-through options together can make invalid, after every key
  /// passed doCheckBackendOption; throw pemo::InputError if invalid.
  virtual void doCheckBackendCombination(const SolverOptions& options) const { (void)options; }
  /// Run the backend from evaluator.initialGuess() and, if it can use them and `dual` is not
  /// empty (then it is checked: sizes m and n, finite), from those multipliers. Set
  /// result.status (the mapped backend status), backendCode, backendMessage, x (size n),
  /// iterations and, if the backend has them, the multipliers; the rest is filled in by solve().
  /// Evaluations go through `evaluator`; when it returns false the backend must stop as soon
  /// as it can.
  virtual void doSolve(Evaluator& evaluator, const SolverOptions& options, const DualStart& dual,
                       SolveResult& result) = 0;
  /// Called when the backend stopped at a point pemo does not certify and every restart
  /// (options.restarts > 0) stalled there too: may change `options` to another way from the
  /// initial guess and return what it changed in a few words; "" (the default) for none.
  virtual std::string doFallback(const Evaluator& evaluator, SolverOptions& options) const {
    (void)evaluator;
    (void)options;
    return {};
  }

  /// doSolve() and pemo's own account of its end: hook exceptions, the final point's values
  /// (or the last finite ones), the status, the certificate, counts and time.
  void run(Evaluator& evaluator, const SolverOptions& options, const DualStart& dual,
           SolveResult& result);
  /// Up to options.restarts restarts from a NotOptimal stop, each with a tighter tolerance.
  void continueAfterEarlyStop(Evaluator& evaluator, const SolverOptions& options,
                              SolveResult& result);

  std::string name_;
};

}  // namespace pemo::solvers
