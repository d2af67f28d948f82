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
#include "pemo/solvers/optimality.hpp"
#include "row_screen.hpp"
#include "variable_map.hpp"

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

// pemo's own options of its NLopt backends. Screening (RowScreen says what it does): SLSQP
// screens by default: its subproblem is dense in the rows, and from a point that a joining row
// finds infeasible it steps back along the linearized rows. MMA and CCSAQ, continued from such a
// point (inside the hole of the shared test annulus_lower_side), stopped at a non-KKT point, so
// they carry every row unless told otherwise. Preconditioning (VariableMap says what it does)
// gives SLSQP's BFGS matrix the curvature it otherwise has to learn; MMA and CCSAQ keep no such
// matrix, so it is off for them. A scaled run's BFGS matrix starts from the curvature at the
// run's start and then has to learn how it changes; rebuilding the map every few evaluations
// (rescale_every) hands it the curvature where the run has got to. Every 15, 20 and 30
// evaluations, examples/robots/'s joint-load problems (ur5_pose's too) took 58-154, 68-187 and
// 83-220 iterations (166-1589 without); the time-optimal ones end their runs sooner.
constexpr const char* kScreenMarginKey = "screen_margin";
constexpr const char* kPreconditionKey = "precondition";
constexpr const char* kRescaleEveryKey = "rescale_every";
struct PemoDefaults {
  double screenMargin;
  bool precondition;
  int rescaleEvery;
  // With a linear f, stop every run, not only the restarts, at the first certified iterate.
  bool stopWhenCertified;
};
constexpr PemoDefaults kSlsqpDefaults{0.5, true, 15, true};
constexpr PemoDefaults kCcsaDefaults{0.0, false, 0, false};
std::vector<OptionInfo> pemoOptions(const PemoDefaults& defaults) {
  std::ostringstream margin;
  margin << defaults.screenMargin;
  return {{"nlopt.screen_margin", "number", margin.str(),
           "carry a two-sided row once it is within this fraction of its half width of a bound; "
           "check the others after the run (0 = carry every row)"},
          {"nlopt.precondition", "integer", defaults.precondition ? "1" : "0",
           "1: run in variables scaled by the Lagrangian Hessian at each run's start, when the "
           "problem has one; 0: in the problem's own"},
          {"nlopt.rescale_every", "integer", std::to_string(defaults.rescaleEvery),
           "evaluations after which a scaled run ends at its first feasible iterate that lowered "
           "f, and the next one starts there with the map rebuilt (0 = never)"}};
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
  Evaluator* evaluator = nullptr;
  const VariableMap* map = nullptr;
  nlopt_opt opt = nullptr;
  Eigen::VectorXd x, gradient;
  int evaluations = 0;
  // The screen and the rows the run carries (keep), for both watches below.
  RowScreen* screen = nullptr;
  const std::vector<char>* keep = nullptr;
  double tolerance = 0.0;
  // When set, an iterate that violates a row the run leaves out ends the run (leftOutAt).
  bool watchLeftOut = false;
  bool leftOutViolated = false;
  Eigen::VectorXd leftOutAt;
  // Rebuild watch (nlopt.rescale_every, 0 = off): the run's first evaluation (its start) and
  // the iterate that ended it for a rebuilt map (rescaleAt).
  int rescaleEvery = 0;
  int runStart = 0;
  double startF = 0.0;
  bool startFeasible = false;
  bool rescaled = false;
  Eigen::VectorXd rescaleAt;
};

// Ends the run at an iterate (a point SLSQP asks a gradient at) once the run has taken
// rescaleEvery evaluations, the iterate meets the rows the run carries (the left-out ones join
// at the rebuild) and it has lowered f (or the run started infeasible). NLopt's SLSQP, stopped or
// out of evaluations, returns the best feasible point it has seen, and its iterates meet equality
// rows only in the limit: on a pose goal that point was the guess, and every capped run started
// there again. At an infeasible iterate the least-squares multipliers weighting H carry the
// violation, not the curvature (a rebuilt talos_arm_joint_load run jumped to a violation of 294),
// and a run that has not lowered f could be ended the same way again.
void watchRescale(ObjectiveData& d, double f) {
  const int done = d.evaluations - d.runStart;
  if (done == 1) {
    d.startF = f;
    d.startFeasible = d.screen->meetsCarried(d.x.data(), *d.keep, d.tolerance, true);
    return;
  }
  if (done < d.rescaleEvery || (d.startFeasible && !(f < d.startF)) ||
      !d.screen->meetsCarried(d.x.data(), *d.keep, d.tolerance, true))
    return;
  d.rescaled = true;
  d.rescaleAt = d.x;
  nlopt_force_stop(d.opt);
}

// NLopt has no iteration callback, so every objective evaluation counts as one iteration.
double objectiveCallback(unsigned, const double* y, double* grad, void* data) {
  auto& d = *static_cast<ObjectiveData*>(data);
  d.map->toX(y, d.x);
  double f = HUGE_VAL;
  const bool ok = d.evaluator->objective(d.x.data(), f) &&
                  (grad == nullptr || d.evaluator->gradient(d.x.data(), d.gradient.data())) &&
                  d.evaluator->iterationDone(++d.evaluations);
  if (!ok) nlopt_force_stop(d.opt);
  if (ok && grad != nullptr) d.map->gradientToY(d.gradient, grad);
  // SLSQP asks for the gradient at the points it moves to (c there comes from the Evaluator's
  // cache of this evaluation).
  if (ok && grad != nullptr && d.watchLeftOut &&
      d.screen->violatesLeftOut(d.x.data(), *d.keep, d.tolerance, !d.map->identity())) {
    d.leftOutViolated = true;
    d.leftOutAt = d.x;
    nlopt_force_stop(d.opt);
  }
  if (ok && d.rescaleEvery > 0 && !d.leftOutViolated &&
      (grad != nullptr || d.evaluations - d.runStart == 1))
    watchRescale(d, f);
  return f;
}

// True when f has no curvature at x: its Hessian (the Lagrangian's with zero multipliers)
// vanishes, as for f = t_f. False without a Hessian.
bool linearObjective(Evaluator& evaluator, const Eigen::VectorXd& x) {
  if (!evaluator.hasHessian()) return false;
  Eigen::VectorXd values(evaluator.hessianNonzeros());
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(evaluator.numConstraints());
  return evaluator.hessianValues(x.data(), 1.0, none.data(), values.data()) && values.isZero(0.0);
}

// Multipliers for the Hessian at the start of the next run: least squares (pemo's
// certificate's) on the rows and bounds at or beyond a bound at x; empty when x cannot be
// evaluated. When the bounds take the whole gradient (a time-optimal run that stopped with t_f
// at its lower bound and the torque rows violated), the fit is redone on the rows alone: what
// matters for the curvature is what the rows would have to carry. At a badly violated point
// (panda_pick: 751 active rows and bounds, 113 variables) this fit is one of many exact ones,
// and roundoff picks which. A unique fit, regularized by μ²|y|² on the unit columns, made the
// weights stable to the printed digits but not the paths, which SLSQP's runs from such points
// lose by themselves: from ten guesses of t_f within 5 ulps of 2 s, with μ = 1e-2 panda_pick
// took 27-29 iterations nine times and 70 once (this fit: 27-85), but talos_arm_time_optimal
// 71-400 (this fit: 25 every time); with μ = 3e-3 and 3e-2 panda_pick spread as before.
Eigen::VectorXd multipliersAt(Evaluator& evaluator, const Eigen::VectorXd& x, double active) {
  KktPoint point;
  if (!evaluator.finalPoint(x, point)) return {};
  OptimalityTolerances tolerances;
  tolerances.active = active;
  Eigen::VectorXd lambda = checkLeastSquares(point, tolerances).constraintMultipliers;
  if (lambda.size() == 0 || !lambda.isZero(0.0)) return lambda;
  point.xLower.setConstant(-HUGE_VAL);
  point.xUpper.setConstant(HUGE_VAL);
  return checkLeastSquares(point, tolerances).constraintMultipliers;
}

using OptPtr = std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)>;

class NloptSolver final : public Solver {
 public:
  NloptSolver(std::string name, nlopt_algorithm algorithm, bool equalities,
              const PemoDefaults& defaults, std::vector<OptionInfo> params)
      : Solver(std::move(name)),
        algorithm_(algorithm),
        equalities_(equalities),
        defaults_(defaults),
        params_(std::move(params)) {
    const std::vector<OptionInfo> own = pemoOptions(defaults);
    params_.insert(params_.begin(), own.begin(), own.end());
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
    if (key == kPreconditionKey && v != 0.0 && v != 1.0) {
      throw InputError("solver option 'nlopt." + key + "': '" + value + "' is not 0 or 1");
    }
    if (key == kRescaleEveryKey && v < 0.0) {
      throw InputError("solver option 'nlopt." + key + "': '" + value +
                       "' is not a number of evaluations (0 = never)");
    }
  }

  double screenMargin(const SolverOptions& options) const {
    const std::string* margin = options.backendOption(options::kNloptPrefix, kScreenMarginKey);
    return margin == nullptr ? defaults_.screenMargin
                             : parseNumber(kScreenMarginKey, *margin, false);
  }

  // A preconditioned SLSQP run can stall where every restart stalls too (ur5 time-optimal from
  // a 3 s guess did, at stationarity 1.5e-3 through three restarts, while the variable map
  // raised the Hessian's null directions to its floor); from the guess in the problem's own
  // variables, BFGS from the identity takes another path.
  std::string doFallback(const Evaluator& evaluator, SolverOptions& options) const override {
    if (!precondition(options) || !evaluator.hasHessian()) return {};
    options.backendOptions[std::string(options::kNloptPrefix) + kPreconditionKey] = "0";
    return "from the initial guess, unscaled";
  }

  int rescaleEvery(const SolverOptions& options) const {
    const std::string* every = options.backendOption(options::kNloptPrefix, kRescaleEveryKey);
    return every == nullptr ? defaults_.rescaleEvery
                            : static_cast<int>(parseNumber(kRescaleEveryKey, *every, true));
  }

  bool precondition(const SolverOptions& options) const {
    const std::string* on = options.backendOption(options::kNloptPrefix, kPreconditionKey);
    return on == nullptr ? defaults_.precondition : parseNumber(kPreconditionKey, *on, true) != 0.0;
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
      else if (key == kScreenMarginKey || key == kPreconditionKey || key == kRescaleEveryKey)
        continue;  // read by doSolve
      else
        nlopt_set_param(opt, key.c_str(), v);
    }
  }

  // One NLopt run from x (overwritten with its final point) on the rows `keep` marks.
  nlopt_result optimize(Evaluator& evaluator, const SolverOptions& options,
                        const std::vector<char>& keep, const VariableMap& map, Eigen::VectorXd& x,
                        ObjectiveData& objective, std::string& message) const {
    const int n = evaluator.numVariables();
    OptPtr opt(nlopt_create(algorithm_, static_cast<unsigned>(n)), &nlopt_destroy);
    if (!opt) throw SolverError(name() + ": nlopt_create failed");
    objective.opt = opt.get();
    objective.map = &map;
    ConstraintRows inequalities(evaluator, false, keep, map);
    ConstraintRows equalities(evaluator, true, keep, map);
    inequalities.setOptimizer(opt.get());
    equalities.setOptimizer(opt.get());

    if (map.identity()) {
      nlopt_set_lower_bounds(opt.get(), evaluator.variableLower().data());
      nlopt_set_upper_bounds(opt.get(), evaluator.variableUpper().data());
    }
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
    Eigen::VectorXd y(n);
    map.toY(x, y.data());
    const nlopt_result code = nlopt_optimize(opt.get(), y.data(), &f);
    map.toX(y.data(), x);
    // NLopt keeps x within its bounds; rows keep it there only to their tolerance (and not
    // where they are screened out), so the point is put back, as NLopt would.
    if (!map.identity())
      x = x.cwiseMax(evaluator.variableLower()).cwiseMin(evaluator.variableUpper());
    message = nlopt_result_to_string(code);
    if (const char* detail = nlopt_get_errmsg(opt.get())) message += std::string(": ") + detail;
    return code;
  }

  // NLopt has no API for multipliers, neither to read them nor to start from them; a dual
  // start only weights the Hessian of the first run's VariableMap.
  void doSolve(Evaluator& evaluator, const SolverOptions& options, const DualStart& dual,
               SolveResult& result) override {
    // NLopt rejects a start outside the bounds; the nearest point inside is what a user means.
    const Eigen::VectorXd x0 = evaluator.initialGuess()
                                   .cwiseMax(evaluator.variableLower())
                                   .cwiseMin(evaluator.variableUpper());
    const int n = evaluator.numVariables();
    Eigen::VectorXd x = x0;
    ObjectiveData objective;
    objective.evaluator = &evaluator;
    objective.x.resize(n);
    objective.gradient.resize(n);
    objective.tolerance = options.constraintTolerance;
    RowScreen screen(evaluator, screenMargin(options));
    objective.screen = &screen;
    std::vector<char> keep = screen.start(x0.data());
    objective.keep = &keep;
    // With a linear f (time-optimal) nothing but the rows bounds a run's steps, so a run goes on
    // ignoring the rows it leaves out once it has crossed them: ur5_time_optimal's first run
    // took t_f to its lower bound, and its restart spent 65 of 72 iterations (each a dense QP
    // over 231 rows) with left-out torque rows up to 1.9 N m beyond their limits before its end
    // let them join. Such a run ends at the first iterate that violates a left-out row, and the
    // next one goes on from there with the rows it brings near. Where f has curvature of its own
    // (joint load) the first steps from the guess cross rows that the optimum does not need
    // (watched, ur5_joint_load's runs ended after two iterations each until every row was
    // carried, and it took 4.7 times as long), so there a run ends only at its own stop.
    if (linearObjective(evaluator, x0)) {
      // SLSQP's own stopping tests watch the change of f and x, and near a time-optimal optimum
      // it went on with small changes for tens of iterations (each a dense QP over the carried
      // rows) after the certificate held, or stopped on them short of it, and a restart ran on
      // from there (talos_arm_time_optimal: 162 iterations). With curvature in f the runs keep
      // their own tests: stopped at certified iterates, vertical_torque's third round started
      // elsewhere and, on the portable kernel path, stalled at a point no restart got past.
      if (defaults_.stopWhenCertified) evaluator.setStopWhenCertified(true);
      objective.watchLeftOut = true;
    }
    const auto outOfBudget = [](nlopt_result c) {
      return c == NLOPT_MAXEVAL_REACHED || c == NLOPT_MAXTIME_REACHED;
    };
    const bool scaled = precondition(options);
    VariableMap map(n);
    Eigen::VectorXd lambda = dual.constraintMultipliers;
    const int every = scaled ? rescaleEvery(options) : 0;
    // One run from x, on as runs with the map rebuilt where the rebuild watch ended the last; a
    // run in scaled variables that fails (the Newton-sized first step of a strongly non-convex
    // cost can leave the region where the rows' linearization holds) is repeated from the same
    // point in the problem's own variables.
    const auto run = [&] {
      for (;;) {
        map.reset();
        if (scaled && !map.build(evaluator, x, lambda)) return NLOPT_FORCED_STOP;
        const Eigen::VectorXd from = x;
        objective.rescaleEvery = map.identity() ? 0 : every;
        objective.runStart = objective.evaluations;
        objective.rescaled = false;
        nlopt_result c =
            optimize(evaluator, options, keep, map, x, objective, result.backendMessage);
        if (objective.rescaled) {
          x = objective.rescaleAt.cwiseMax(evaluator.variableLower())
                  .cwiseMin(evaluator.variableUpper());
          // The rows the iterate brings near join here: a run that is ended this way never
          // reaches its own end, where they would (joint load: 3000 evaluations with left-out
          // torque rows crossed), and after the extension no row left out is active.
          screen.admit(x.data(), keep);
          lambda = multipliersAt(evaluator, x, options.constraintTolerance);
          continue;
        }
        if (c < 0 && c != NLOPT_FORCED_STOP && !map.identity()) {
          map.reset();
          x = from;
          objective.rescaleEvery = 0;
          c = optimize(evaluator, options, keep, map, x, objective, result.backendMessage);
        }
        return c;
      }
    };
    nlopt_result code;
    for (;;) {
      objective.leftOutViolated = false;
      code = run();
      if (objective.leftOutViolated) x = objective.leftOutAt;
      const bool ended = code > 0 && !outOfBudget(code);
      if (!((ended || objective.leftOutViolated) && screen.extend(x.data(), keep, !map.identity())))
        break;
      if (scaled) lambda = multipliersAt(evaluator, x, options.constraintTolerance);
    }
    if (evaluator.stopReason() == StopReason::None && !outOfBudget(code) &&
        screen.shouldRetry(x.data(), options.constraintTolerance)) {
      keep.assign(keep.size(), 1);
      x = x0;
      lambda = dual.constraintMultipliers;
      code = run();
    }
    result.backendCode = static_cast<int>(code);
    result.status = mapStatus(code);
    result.x = x;
    result.iterations = objective.evaluations;
  }

  nlopt_algorithm algorithm_;
  bool equalities_;
  PemoDefaults defaults_;
  std::vector<OptionInfo> params_;
};

}  // namespace

std::unique_ptr<Solver> makeSlsqpSolver() {
  return std::make_unique<NloptSolver>("slsqp", NLOPT_LD_SLSQP, true, kSlsqpDefaults,
                                       std::vector<OptionInfo>{});
}

std::unique_ptr<Solver> makeMmaSolver() {
  return std::make_unique<NloptSolver>("mma", NLOPT_LD_MMA, false, kCcsaDefaults, kCcsaParams);
}

std::unique_ptr<Solver> makeCcsaqSolver() {
  return std::make_unique<NloptSolver>("ccsaq", NLOPT_LD_CCSAQ, false, kCcsaDefaults, kCcsaParams);
}

}  // namespace pemo::solvers::detail
