#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlopt.h>

#include "builtin_solvers.hpp"
#include "constraint_rows.hpp"
#include "pemo/core/error.hpp"
#include "pemo/solvers/evaluator.hpp"
#include "row_screen.hpp"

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

// pemo's own option of its NLopt backends (RowScreen says what it does). SLSQP screens by
// default: its subproblem is dense in the rows, and from a point that a joining row finds
// infeasible it steps back along the linearized rows. MMA and CCSAQ, continued from such a point
// (inside the hole of the shared test annulus_lower_side), stopped at a non-KKT point, so they
// carry every row unless told otherwise.
constexpr const char* kScreenMarginKey = "screen_margin";
constexpr double kSlsqpScreenMargin = 0.5;
OptionInfo screenOption(double margin) {
  std::ostringstream text;
  text << margin;
  return {"nlopt.screen_margin", "number", text.str(),
          "carry a two-sided row once it is within this fraction of its half width of a bound; "
          "check the others after the run (0 = carry every row)"};
}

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
  NloptSolver(std::string name, nlopt_algorithm algorithm, bool equalities, double screenMargin,
              std::vector<OptionInfo> params)
      : Solver(std::move(name)),
        algorithm_(algorithm),
        equalities_(equalities),
        screenMargin_(screenMargin),
        params_(std::move(params)) {
    params_.insert(params_.begin(), screenOption(screenMargin));
  }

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
    const double v = parseNumber(key, value, info->type == "integer");
    if (key == kScreenMarginKey && !(v >= 0.0 && v <= 1.0)) {
      throw InputError("solver option 'nlopt." + key + "': '" + value + "' is not in [0, 1]");
    }
  }

  double screenMargin(const SolverOptions& options) const {
    const std::string* margin = options.backendOption(options::kNloptPrefix, kScreenMarginKey);
    return margin == nullptr ? screenMargin_ : parseNumber(kScreenMarginKey, *margin, false);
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
      else if (key == kScreenMarginKey)
        continue;  // read by doSolve
      else
        nlopt_set_param(opt, key.c_str(), v);
    }
  }

  // One NLopt run from x (overwritten with its final point) on the rows `keep` marks.
  nlopt_result optimize(Evaluator& evaluator, const SolverOptions& options,
                        const std::vector<char>& keep, Eigen::VectorXd& x, ObjectiveData& objective,
                        std::string& message) const {
    const int n = evaluator.numVariables();
    OptPtr opt(nlopt_create(algorithm_, static_cast<unsigned>(n)), &nlopt_destroy);
    if (!opt) throw SolverError(name() + ": nlopt_create failed");
    objective.opt = opt.get();
    ConstraintRows inequalities(evaluator, false, keep);
    ConstraintRows equalities(evaluator, true, keep);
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
    // Runs after the first share one evaluation budget.
    nlopt_set_maxeval(opt.get(), std::max(1, nlopt_get_maxeval(opt.get()) - objective.evaluations));
    double f = 0.0;
    const nlopt_result code = nlopt_optimize(opt.get(), x.data(), &f);
    message = nlopt_result_to_string(code);
    if (const char* detail = nlopt_get_errmsg(opt.get())) message += std::string(": ") + detail;
    return code;
  }

  // NLopt has no API for multipliers, neither to read them nor to start from them.
  void doSolve(Evaluator& evaluator, const SolverOptions& options, const DualStart&,
               SolveResult& result) override {
    // NLopt rejects a start outside the bounds; the nearest point inside is what a user means.
    const Eigen::VectorXd x0 = evaluator.initialGuess()
                                   .cwiseMax(evaluator.variableLower())
                                   .cwiseMin(evaluator.variableUpper());
    Eigen::VectorXd x = x0;
    ObjectiveData objective{&evaluator, nullptr};
    RowScreen screen(evaluator, screenMargin(options));
    std::vector<char> keep = screen.start(x0.data());
    const auto outOfBudget = [](nlopt_result c) {
      return c == NLOPT_MAXEVAL_REACHED || c == NLOPT_MAXTIME_REACHED;
    };
    nlopt_result code;
    do {
      code = optimize(evaluator, options, keep, x, objective, result.backendMessage);
    } while (code > 0 && !outOfBudget(code) && screen.extend(x.data(), keep));
    if (evaluator.stopReason() == StopReason::None && !outOfBudget(code) &&
        screen.shouldRetry(x.data(), options.constraintTolerance)) {
      keep.assign(keep.size(), 1);
      x = x0;
      code = optimize(evaluator, options, keep, x, objective, result.backendMessage);
    }
    result.backendCode = static_cast<int>(code);
    result.status = mapStatus(code);
    result.x = x;
    result.iterations = objective.evaluations;
  }

  nlopt_algorithm algorithm_;
  bool equalities_;
  double screenMargin_;
  std::vector<OptionInfo> params_;
};

}  // namespace

std::unique_ptr<Solver> makeSlsqpSolver() {
  return std::make_unique<NloptSolver>("slsqp", NLOPT_LD_SLSQP, true, kSlsqpScreenMargin,
                                       std::vector<OptionInfo>{});
}

std::unique_ptr<Solver> makeMmaSolver() {
  return std::make_unique<NloptSolver>("mma", NLOPT_LD_MMA, false, 0.0, kCcsaParams);
}

std::unique_ptr<Solver> makeCcsaqSolver() {
  return std::make_unique<NloptSolver>("ccsaq", NLOPT_LD_CCSAQ, false, 0.0, kCcsaParams);
}

}  // namespace pemo::solvers::detail
