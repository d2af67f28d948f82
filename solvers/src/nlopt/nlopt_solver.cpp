#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <nlopt.h>

#include "builtin_solvers.hpp"
#include "constraint_rows.hpp"
#include "pemo/core/error.hpp"
#include "pemo/solvers/evaluator.hpp"

namespace pemo::solvers::detail {

namespace {

// Stopping criteria every NLopt algorithm takes, set through nlopt_set_<name>.
const std::vector<OptionInfo> kStoppingOptions = {
    {"nlopt.ftol_rel", "number", "tolerance", "relative change of f that stops the run"},
    {"nlopt.ftol_abs", "number", "0", "absolute change of f that stops the run"},
    {"nlopt.xtol_rel", "number", "tolerance", "relative change of x that stops the run"},
    {"nlopt.xtol_abs", "number", "0", "absolute change of every x_i that stops the run"},
    {"nlopt.stopval", "number", "-inf", "stop when f reaches this value"},
    {"nlopt.maxeval", "integer", "max_iterations", "objective evaluations before stopping"},
};

// Parameters MMA and CCSAQ read through nlopt_set_param (NLopt 2.7).
const std::vector<OptionInfo> kCcsaParams = {
    {"nlopt.inner_maxeval", "integer", "0", "inner iterations per outer one (0 = no limit)"},
    {"nlopt.verbosity", "integer", "0", "print progress to stdout when > 0"},
    {"nlopt.dual_ftol_rel", "number", "1e-14", "ftol_rel of the dual subproblem"},
    {"nlopt.dual_xtol_rel", "number", "0", "xtol_rel of the dual subproblem"},
    {"nlopt.dual_maxeval", "integer", "100000", "evaluation limit of the dual subproblem"},
};

double parseNumber(const std::string& key, const std::string& value, bool integer) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || errno == ERANGE || std::isnan(v) ||
      (integer && (v != std::floor(v) || std::fabs(v) > 2e9))) {
    throw InputError("solver option 'nlopt." + key + "': '" + value + "' is not " +
                     (integer ? "an integer" : "a number"));
  }
  return v;
}

SolveStatus mapStatus(nlopt_result code) {
  switch (code) {
    case NLOPT_SUCCESS:
    case NLOPT_STOPVAL_REACHED:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED:
      return SolveStatus::Solved;
    // Roundoff stops SLSQP near an optimum more often than anywhere else; pemo's feasibility
    // check turns it into Infeasible when the point is not feasible.
    case NLOPT_ROUNDOFF_LIMITED:
      return SolveStatus::Acceptable;
    case NLOPT_MAXEVAL_REACHED:
      return SolveStatus::IterationLimit;
    case NLOPT_MAXTIME_REACHED:
      return SolveStatus::TimeLimit;
    case NLOPT_FORCED_STOP:
      return SolveStatus::UserStop;
    case NLOPT_INVALID_ARGS:
      return SolveStatus::InvalidProblem;
    default:
      return SolveStatus::NumericalError;
  }
}

struct ObjectiveData {
  Evaluator* evaluator;
  nlopt_opt opt;
  int evaluations = 0;
};

// NLopt has no iteration callback, so every objective evaluation counts as one iteration.
double objectiveCallback(unsigned, const double* x, double* grad, void* data) {
  auto& d = *static_cast<ObjectiveData*>(data);
  double f = HUGE_VAL;
  const bool ok = d.evaluator->objective(x, f) &&
                  (grad == nullptr || d.evaluator->gradient(x, grad)) &&
                  d.evaluator->iterationDone(++d.evaluations);
  if (!ok) nlopt_force_stop(d.opt);
  return f;
}

using OptPtr = std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)>;

class NloptSolver final : public Solver {
 public:
  NloptSolver(std::string name, nlopt_algorithm algorithm, bool equalities,
              std::vector<OptionInfo> params)
      : Solver(std::move(name)),
        algorithm_(algorithm),
        equalities_(equalities),
        params_(std::move(params)) {}

 private:
  const char* doOptionPrefix() const override { return options::kNloptPrefix; }
  bool doSupportsEqualities() const override { return equalities_; }

  std::vector<OptionInfo> doBackendOptions() const override {
    std::vector<OptionInfo> all = kStoppingOptions;
    all.insert(all.end(), params_.begin(), params_.end());
    return all;
  }

  const OptionInfo* find(const std::string& key) const {
    for (const auto* list : {&kStoppingOptions, &params_}) {
      for (const OptionInfo& info : *list) {
        if (info.name == options::kNloptPrefix + key) return &info;
      }
    }
    return nullptr;
  }

  void doCheckBackendOption(const std::string& key, const std::string& value) const override {
    const OptionInfo* info = find(key);
    if (info == nullptr) {
      std::string known;
      for (const OptionInfo& o : doBackendOptions()) known += (known.empty() ? "" : ", ") + o.name;
      throw InputError("unknown solver option 'nlopt." + key + "' for " + name() +
                       " (known: " + known + ")");
    }
    parseNumber(key, value, info->type == "integer");
  }

  void apply(nlopt_opt opt, const SolverOptions& options) const {
    nlopt_set_ftol_rel(opt, options.tolerance);
    nlopt_set_xtol_rel(opt, options.tolerance);
    nlopt_set_maxeval(opt, options.maxIterations);
    if (std::isfinite(options.maxWallTime)) nlopt_set_maxtime(opt, options.maxWallTime);
    if (options.printLevel > 0 && find("verbosity") != nullptr) {
      nlopt_set_param(opt, "verbosity", options.printLevel);
    }
    const std::size_t prefix = std::string(options::kNloptPrefix).size();
    for (const auto& [fullKey, text] : options.backendOptions) {
      if (fullKey.compare(0, prefix, options::kNloptPrefix) != 0) continue;
      const std::string key = fullKey.substr(prefix);
      const double v = parseNumber(key, text, find(key)->type == "integer");
      if (key == "ftol_rel")
        nlopt_set_ftol_rel(opt, v);
      else if (key == "ftol_abs")
        nlopt_set_ftol_abs(opt, v);
      else if (key == "xtol_rel")
        nlopt_set_xtol_rel(opt, v);
      else if (key == "xtol_abs")
        nlopt_set_xtol_abs1(opt, v);
      else if (key == "stopval")
        nlopt_set_stopval(opt, v);
      else if (key == "maxeval")
        nlopt_set_maxeval(opt, static_cast<int>(v));
      else
        nlopt_set_param(opt, key.c_str(), v);
    }
  }

  // NLopt has no API for multipliers, neither to read them nor to start from them.
  void doSolve(Evaluator& evaluator, const SolverOptions& options, const DualStart&,
               SolveResult& result) override {
    const int n = evaluator.numVariables();
    OptPtr opt(nlopt_create(algorithm_, static_cast<unsigned>(n)), &nlopt_destroy);
    if (!opt) throw SolverError(name() + ": nlopt_create failed");

    ObjectiveData objective{&evaluator, opt.get()};
    ConstraintRows inequalities(evaluator, false);
    ConstraintRows equalities(evaluator, true);
    inequalities.setOptimizer(opt.get());
    equalities.setOptimizer(opt.get());

    nlopt_set_lower_bounds(opt.get(), evaluator.variableLower().data());
    nlopt_set_upper_bounds(opt.get(), evaluator.variableUpper().data());
    nlopt_set_min_objective(opt.get(), objectiveCallback, &objective);
    const std::vector<double> ineqTol(inequalities.size(), options.constraintTolerance);
    const std::vector<double> eqTol(equalities.size(), options.constraintTolerance);
    if (inequalities.size() > 0) {
      nlopt_add_inequality_mconstraint(opt.get(), inequalities.size(), ConstraintRows::evaluate,
                                       &inequalities, ineqTol.data());
    }
    if (equalities.size() > 0) {
      nlopt_add_equality_mconstraint(opt.get(), equalities.size(), ConstraintRows::evaluate,
                                     &equalities, eqTol.data());
    }
    apply(opt.get(), options);

    // NLopt rejects a start outside the bounds; the nearest point inside is what a user means.
    Eigen::VectorXd x = evaluator.initialGuess()
                            .cwiseMax(evaluator.variableLower())
                            .cwiseMin(evaluator.variableUpper());
    double f = 0.0;
    const nlopt_result code = nlopt_optimize(opt.get(), x.data(), &f);

    result.backendCode = static_cast<int>(code);
    result.backendMessage = nlopt_result_to_string(code);
    if (const char* detail = nlopt_get_errmsg(opt.get())) {
      result.backendMessage += std::string(": ") + detail;
    }
    result.status = mapStatus(code);
    result.x = x;
    result.iterations = objective.evaluations;
  }

  nlopt_algorithm algorithm_;
  bool equalities_;
  std::vector<OptionInfo> params_;
};

}  // namespace

std::unique_ptr<Solver> makeSlsqpSolver() {
  return std::make_unique<NloptSolver>("slsqp", NLOPT_LD_SLSQP, true, std::vector<OptionInfo>{});
}

std::unique_ptr<Solver> makeMmaSolver() {
  return std::make_unique<NloptSolver>("mma", NLOPT_LD_MMA, false, kCcsaParams);
}

std::unique_ptr<Solver> makeCcsaqSolver() {
  return std::make_unique<NloptSolver>("ccsaq", NLOPT_LD_CCSAQ, false, kCcsaParams);
}

}  // namespace pemo::solvers::detail
