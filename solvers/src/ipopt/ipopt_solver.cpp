#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>

#include <IpIpoptApplication.hpp>
#include <IpOptionsList.hpp>

#include "builtin_solvers.hpp"
#include "ipopt_clock.hpp"
#include "ipopt_options.hpp"
#include "ldl_slot.hpp"
#include "pemo/core/error.hpp"
#include "pemo_tnlp.hpp"

namespace pemo::solvers::detail {

namespace {

const char* returnName(Ipopt::ApplicationReturnStatus code) {
  switch (code) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "unknown Ipopt return status";
}

SolveStatus mapStatus(Ipopt::ApplicationReturnStatus code, bool feasible) {
  switch (code) {
    case Ipopt::Solve_Succeeded:
      return SolveStatus::Solved;
    case Ipopt::Solved_To_Acceptable_Level:
    case Ipopt::Feasible_Point_Found:
      return SolveStatus::Acceptable;
    case Ipopt::Infeasible_Problem_Detected:
      return SolveStatus::Infeasible;
    // Restoration fails both on locally infeasible problems and on numerical trouble; the
    // final point's violation tells them apart.
    case Ipopt::Restoration_Failed:
      return feasible ? SolveStatus::NumericalError : SolveStatus::Infeasible;
    case Ipopt::User_Requested_Stop:
      return SolveStatus::UserStop;
    case Ipopt::Maximum_Iterations_Exceeded:
      return SolveStatus::IterationLimit;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return SolveStatus::TimeLimit;
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
    case Ipopt::Invalid_Problem_Definition:
    case Ipopt::Invalid_Option:
      return SolveStatus::InvalidProblem;
    default:
      return SolveStatus::NumericalError;
  }
}

// Ipopt options whose output or effect shows Ipopt's CPU and system times: with any of them set
// (or pemo's print_level > 0) Ipopt's clocks are the precise ones (ipopt_clock.hpp).
constexpr const char* kClockOptions[] = {"print_level", "file_print_level", "output_file",
                                         "print_timing_statistics", "max_cpu_time"};

bool wantsPreciseClocks(const SolverOptions& options) {
  if (options.printLevel > 0) return true;
  for (const char* name : kClockOptions) {
    if (options.backendOption(options::kIpoptPrefix, name) != nullptr) return true;
  }
  return false;
}

// Warm-start values, chosen on the refinement rounds of the paper's tasks and the real robots
// (docs/solvers.md, "Multipliers and warm starts"). A round's start violates its new rows, by
// 7e-3 after a first round and by 1e-6 in a last one: x, the slacks and the bound multipliers
// are moved into the interior by that violation (absolute and relative to the bounds' range),
// within [kMinWarmPush, kMaxWarmPush]. A fixed 1e-2 left a start that was optimal but for 1e-6 as
// far off as one 7e-3 away (each round took 16-17 iterations on TALOS' arm, 54 and 73 for the last
// two of vertical_torque); pushes far below the violation stall the first steps at the other
// rows' bounds (1e-6 for the 7e-3 round: 28 iterations instead of 17). mu_init acts only with
// mu_strategy monotone (Ipopt's default whenever the problem gives a Hessian: solver.hessian
// exact or partitioned_sr1), where Ipopt's 0.1 drives the iterate away from the start; a warm
// round starts on the last barrier of a cold solve (warmStartMu), where 1e-8 spent 4 more
// iterations per round on a barrier ten times that one (TALOS' arm 80 -> 74 iterations, the
// paper's time_optimal 52 -> 47, ur5_time_optimal 53 -> 45); with limited-memory Ipopt picks mu
// adaptively and ignores it.
constexpr double kMinWarmPush = 1e-4;
constexpr double kMaxWarmPush = 1e-2;

/// Ipopt's last barrier parameter in monotone mode for tolerance @p tol: min(tol,
/// compl_inf_tol) / (barrier_tol_factor + 1), with Ipopt's defaults 1e-4 and 10.
double warmStartMu(double tol) {
  return std::min(tol, 1e-4) / 11.0;
}

/// The warm start's push: the start's worst violation, within [kMinWarmPush, kMaxWarmPush]
/// (the largest when the start cannot be evaluated; the solve then stops at its first step).
double warmStartPush(Evaluator& evaluator) {
  double violation = kMaxWarmPush;
  evaluator.initialViolation(violation);
  return std::clamp(violation, kMinWarmPush, kMaxWarmPush);
}

class IpoptSolver final : public Solver {
 public:
  IpoptSolver() : Solver("ipopt") {}

 private:
  const char* doOptionPrefix() const override { return options::kIpoptPrefix; }
  bool doSupportsEqualities() const override { return true; }
  std::vector<OptionInfo> doBackendOptions() const override { return ipoptOptionList(); }
  void doCheckBackendOption(const std::string& key, const std::string& value) const override {
    checkIpoptOption(key, value);
  }
  void doCheckBackendCombination(const SolverOptions& options) const override {
    checkPemoLinearSolverOptions(options);
  }

  void doSolve(Evaluator& evaluator, const SolverOptions& options, const DualStart& dual,
               SolveResult& result) override {
    std::lock_guard<std::mutex> lock(ipoptMutex());
    evaluator.restartClock();
    setIpoptPreciseClocks(wantsPreciseClocks(options));
    // A fresh application per solve: nothing of a previous solve (options, warm start,
    // journals) can leak into this one.
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app =
        new Ipopt::IpoptApplication(options.printLevel > 0, false);
    Ipopt::OptionsList& list = *app->Options();
    list.SetNumericValue("tol", options.tolerance);
    list.SetNumericValue("constr_viol_tol", options.constraintTolerance);
    list.SetIntegerValue("max_iter", options.maxIterations);
    list.SetIntegerValue("print_level", options.printLevel);
    if (options.printLevel == 0) list.SetStringValue("sb", "yes");
    list.SetStringValue("hessian_approximation",
                        evaluator.hasHessian() ? "exact" : "limited-memory");
    for (const IpoptDefault& d : kIpoptDefaults) setIpoptOption(*app, d.name, d.value);
    if (!dual.empty()) {
      list.SetStringValue(kWarmStartInitPoint, "yes");
      const double push = warmStartPush(evaluator);
      list.SetNumericValue(kWarmStartBoundPush, push);
      list.SetNumericValue(kWarmStartBoundFrac, push);
      list.SetNumericValue(kWarmStartSlackBoundPush, push);
      list.SetNumericValue(kWarmStartSlackBoundFrac, push);
      list.SetNumericValue(kWarmStartMultBoundPush, push);
      list.SetNumericValue(kMuInit, warmStartMu(options.tolerance));
    }
    // Pass-through last, so a user's ipopt.* overrides pemo's choices above, kIpoptDefaults too.
    const std::size_t prefix = std::string(options::kIpoptPrefix).size();
    for (const auto& [key, value] : options.backendOptions) {
      if (key.compare(0, prefix, options::kIpoptPrefix) == 0) {
        setIpoptOption(*app, key.substr(prefix), value);
      }
    }
    const bool pemoSolver = usesPemoLinearSolver(options);
    // MA27's default scaling, mc19, is HSL's; pemo's solver needs none (a user's choice stays).
    if (pemoSolver &&
        options.backendOption(options::kIpoptPrefix, kLinearSystemScaling) == nullptr) {
      list.SetStringValue(kLinearSystemScaling, "none");
    }
    // "" skips reading an ipopt.opt file from the working directory.
    const Ipopt::ApplicationReturnStatus init = app->Initialize("");
    if (init != Ipopt::Solve_Succeeded) {
      throw SolverError(std::string("ipopt: initialization failed (") + returnName(init) + ")");
    }

    // Every solve, since Ipopt's loader replaces the MA27 slot whenever it loads libhsl.so (for
    // HSL's MA57 and the like, or MC19 with MUMPS).
    if (pemoSolver) installPemoLinearSolver();
    Ipopt::SmartPtr<PemoTnlp> tnlp = new PemoTnlp(evaluator, dual);
    const Ipopt::ApplicationReturnStatus code =
        app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(tnlp)));

    result.backendCode = static_cast<int>(code);
    result.backendMessage = returnName(code);
    result.status = mapStatus(code, tnlp->finalViolation() <= options.constraintTolerance);
    // Ipopt's two ways of giving up on feasibility, said in words (the Evaluator's reasons
    // replace these when it stopped the solve).
    if (code == Ipopt::Infeasible_Problem_Detected)
      result.message =
          "ipopt converged to a point of local infeasibility: the constraints may have no "
          "feasible point near the start";
    if (code == Ipopt::Restoration_Failed)
      result.message =
          "ipopt's restoration phase failed: it found no step that reduces the constraint "
          "violation";
    result.x = tnlp->x();
    result.constraintMultipliers = tnlp->constraintMultipliers();
    result.boundMultipliers = tnlp->boundMultipliers();
    result.iterations = tnlp->iterations();
  }
};

}  // namespace

std::unique_ptr<Solver> makeIpoptSolver() {
  return std::make_unique<IpoptSolver>();
}

}  // namespace pemo::solvers::detail
