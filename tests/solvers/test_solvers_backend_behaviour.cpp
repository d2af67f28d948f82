// Behaviour every backend must share beyond reaching optima: infeasibility, NaN, exceptions,
// limits and the iteration callback.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "pemo/core/error.hpp"
#include "pemo/solvers/registry.hpp"
#include "solvers_test_problems.hpp"

namespace pemo::solvers {
namespace {

using test::SpecProblem;

class SolversEveryBackend : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Solver> solver() const { return makeSolver(GetParam()); }
};

// min (x - 3)^2 on [-10, 10] from x = 0, but the objective is NaN beyond x = 1, so every backend
// steps into NaN after its first evaluations.
test::ProblemSpec nanBeyondOne() {
  test::ProblemSpec s;
  s.n = 1;
  s.m = 0;
  s.xLower = Eigen::VectorXd::Constant(1, -10);
  s.xUpper = Eigen::VectorXd::Constant(1, 10);
  s.cLower.resize(0);
  s.cUpper.resize(0);
  s.x0 = Eigen::VectorXd::Zero(1);
  s.values = [](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd>) {
    f = x[0] > 1 ? std::numeric_limits<double>::quiet_NaN() : std::pow(x[0] - 3, 2);
  };
  s.derivatives = [](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                     Eigen::Ref<Eigen::VectorXd>) { g[0] = 2 * (x[0] - 3); };
  return s;
}

TEST_P(SolversEveryBackend, InfeasibleProblemIsNotReportedSolved) {
  SpecProblem problem(test::infeasible());
  SolverOptions options;
  const SolveResult result = solver()->solve(problem, options);
  EXPECT_FALSE(result.success()) << toString(result.status) << " " << result.backendMessage;
  EXPECT_EQ(result.status, SolveStatus::Infeasible)
      << toString(result.status) << " " << result.backendMessage;
  // The two constraints are at least 3/sqrt(2) - 1 apart along x0 = x1; pemo measures it.
  EXPECT_GT(result.maxViolation, 0.5);
  // KKT conditions at an infeasible point say nothing: no certificate, and the reason why.
  EXPECT_FALSE(result.optimality.certified);
  EXPECT_EQ(result.optimality.multipliers, MultiplierSource::None);
  EXPECT_NE(result.optimality.describe().find("not checked: the point is infeasible"),
            std::string::npos)
      << result.optimality.describe();
}

TEST_P(SolversEveryBackend, NanObjectiveGivesNumericalError) {
  SpecProblem problem(nanBeyondOne());
  const SolveResult result = solver()->solve(problem, {});
  EXPECT_EQ(result.status, SolveStatus::NumericalError) << result.backendMessage;
  EXPECT_NE(result.message.find("objective"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("NaN"), std::string::npos) << result.message;
  EXPECT_FALSE(result.success());
}

TEST_P(SolversEveryBackend, NanAtStartGivesNumericalError) {
  test::ProblemSpec spec = nanBeyondOne();
  spec.x0[0] = 2.0;
  SpecProblem problem(spec);
  const SolveResult result = solver()->solve(problem, {});
  EXPECT_EQ(result.status, SolveStatus::NumericalError) << result.backendMessage;
  EXPECT_EQ(problem.valueCalls, 2) << "one stopped evaluation plus pemo's final re-evaluation";
}

TEST_P(SolversEveryBackend, NanJacobianIsNamed) {
  test::KnownProblem known = test::hs035();
  auto derivatives = known.spec.derivatives;
  known.spec.derivatives = [derivatives](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                                         Eigen::Ref<Eigen::VectorXd> j) {
    derivatives(x, g, j);
    j[1] = std::numeric_limits<double>::infinity();
  };
  SpecProblem problem(known.spec);
  const SolveResult result = solver()->solve(problem, {});
  EXPECT_EQ(result.status, SolveStatus::NumericalError);
  EXPECT_NE(result.message.find("jacobian returned Inf at entry 1"), std::string::npos)
      << result.message;
}

// Not a pemo::Error, so a bug: it propagates (a pemo::Error ends the solve with a status, see
// test_solvers_evaluation_faults.cpp).
TEST_P(SolversEveryBackend, HookExceptionIsRethrownAfterTheBackendReturns) {
  test::KnownProblem known = test::hs035();
  int calls = 0;
  auto derivatives = known.spec.derivatives;
  known.spec.derivatives = [&calls, derivatives](const Eigen::VectorXd& x,
                                                 Eigen::Ref<Eigen::VectorXd> g,
                                                 Eigen::Ref<Eigen::VectorXd> j) {
    if (++calls == 2) throw std::domain_error("dynamics diverged");
    derivatives(x, g, j);
  };
  SpecProblem problem(known.spec);
  auto s = solver();
  try {
    s->solve(problem, {});
    ADD_FAILURE() << "no exception";
  } catch (const std::domain_error& e) {
    EXPECT_STREQ(e.what(), "dynamics diverged");
  }
  EXPECT_EQ(calls, 2) << "the hook must not be called again after it threw";
}

TEST_P(SolversEveryBackend, IterationLimit) {
  SpecProblem problem(test::rosenbrockDisk().spec);
  SolverOptions options;
  options.maxIterations = 3;
  const SolveResult result = solver()->solve(problem, options);
  EXPECT_EQ(result.status, SolveStatus::IterationLimit) << result.backendMessage;
  EXPECT_LE(result.iterations, 3);
}

TEST_P(SolversEveryBackend, WallTimeLimit) {
  test::KnownProblem known = test::rosenbrockDisk();
  auto values = known.spec.values;
  known.spec.values = [values](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    values(x, f, c);
  };
  SpecProblem problem(known.spec);
  SolverOptions options;
  options.maxWallTime = 0.05;
  const SolveResult result = solver()->solve(problem, options);
  EXPECT_EQ(result.status, SolveStatus::TimeLimit) << result.backendMessage;
  // It stops at the first check after the limit: a few evaluations late at most.
  EXPECT_LT(result.wallTime, 0.05 + 0.2);
}

TEST_P(SolversEveryBackend, CallbackSeesProgressAndCanStop) {
  SpecProblem problem(test::rosenbrockDisk().spec);
  SolverOptions options;
  std::vector<IterationInfo> seen;
  options.onIteration = [&seen](const IterationInfo& info) {
    seen.push_back(info);
    return seen.size() < 4;
  };
  const SolveResult result = solver()->solve(problem, options);
  EXPECT_EQ(result.status, SolveStatus::UserStop) << result.backendMessage;
  ASSERT_EQ(seen.size(), 4u);
  for (std::size_t k = 1; k < seen.size(); ++k) {
    EXPECT_GT(seen[k].iteration, seen[k - 1].iteration);
    EXPECT_GE(seen[k].elapsed, seen[k - 1].elapsed);
    EXPECT_TRUE(std::isfinite(seen[k].objective));
    EXPECT_GE(seen[k].maxViolation, 0.0);
  }
  // Every backend reports its start first: f(0, 0) = 1, feasible.
  EXPECT_NEAR(seen.front().objective, 1.0, 1e-12);
  EXPECT_EQ(seen.front().maxViolation, 0.0);
}

TEST_P(SolversEveryBackend, ProblemIsRejectedBeforeTheBackendRuns) {
  struct Case {
    const char* what;
    std::function<void(test::ProblemSpec&)> spoil;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"row out of range", [](test::ProblemSpec& s) { s.jacobian[1].row = s.m; },
       "jacobian structure entry 1"},
      {"negative column", [](test::ProblemSpec& s) { s.jacobian[0].col = -1; },
       "jacobian structure entry 0"},
      {"duplicate", [](test::ProblemSpec& s) { s.jacobian[2] = s.jacobian[0]; }, "twice"},
      {"bounds size", [](test::ProblemSpec& s) { s.cUpper.resize(s.m + 1); },
       "constraint upper bound has size"},
      {"x0 size", [](test::ProblemSpec& s) { s.x0.resize(s.n - 1); }, "initial guess has size"},
      {"x0 NaN", [](test::ProblemSpec& s) { s.x0[0] = std::nan(""); }, "not finite"},
      {"lower > upper", [](test::ProblemSpec& s) { s.xLower[2] = 6.0; }, "variable bounds"},
      {"NaN bound", [](test::ProblemSpec& s) { s.cLower[0] = std::nan(""); }, "constraint bounds"},
  };
  for (const Case& c : cases) {
    test::ProblemSpec spec = test::hs071().spec;
    c.spoil(spec);
    SpecProblem problem(spec);
    const SolveResult result = solver()->solve(problem, {});
    EXPECT_EQ(result.status, SolveStatus::InvalidProblem) << c.what;
    EXPECT_NE(result.message.find(c.message), std::string::npos)
        << c.what << ": " << result.message;
    EXPECT_EQ(problem.valueCalls + problem.derivativeCalls, 0) << c.what;
  }
}

TEST_P(SolversEveryBackend, HessianStructureMustBeLowerTriangle) {
  test::KnownProblem known = test::hs071();
  known.spec.hessian[1] = {0, 1};
  SpecProblem problem(known.spec);
  problem.useHessian = true;
  const SolveResult result = solver()->solve(problem, {});
  EXPECT_EQ(result.status, SolveStatus::InvalidProblem);
  EXPECT_NE(result.message.find("hessian structure"), std::string::npos) << result.message;
}

TEST_P(SolversEveryBackend, UnknownOptionsAreRejected) {
  SpecProblem problem(test::hs035().spec);
  auto s = solver();
  const std::string own = s->name() == "ipopt" ? "ipopt." : "nlopt.";
  for (const std::string& key : {std::string("tolerance_typo"), own + "no_such_option"}) {
    SolverOptions options;
    options.backendOptions[key] = "1";
    try {
      s->solve(problem, options);
      ADD_FAILURE() << key << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(problem.valueCalls, 0);
  SolverOptions bad;
  bad.tolerance = -1;
  EXPECT_THROW(s->solve(problem, bad), InputError);
}

TEST_P(SolversEveryBackend, OtherBackendsOptionsAreIgnored) {
  SpecProblem problem(test::hs035().spec);
  auto s = solver();
  SolverOptions options;
  const SolveResult plain = s->solve(problem, options);
  options.backendOptions[s->name() == "ipopt" ? "nlopt.no_such_option" : "ipopt.no_such_option"] =
      "1";
  SpecProblem same(test::hs035().spec);
  const SolveResult r = s->solve(same, options);
  EXPECT_NE(r.status, SolveStatus::InvalidProblem) << r.message;
  EXPECT_EQ(r.status, plain.status);
  EXPECT_EQ(r.x, plain.x) << "the foreign key changed the run";
}

TEST_P(SolversEveryBackend, ListsItsOptions) {
  const auto list = solver()->backendOptions();
  ASSERT_FALSE(list.empty());
  const std::string own = GetParam() == "ipopt" ? "ipopt." : "nlopt.";
  for (const OptionInfo& info : list) {
    EXPECT_EQ(info.name.rfind(own, 0), 0u) << info.name;
    EXPECT_TRUE(info.type == "number" || info.type == "integer" || info.type == "string")
        << info.name;
  }
}

INSTANTIATE_TEST_SUITE_P(AllBackends, SolversEveryBackend, ::testing::ValuesIn(solverNames()));

}  // namespace
}  // namespace pemo::solvers
