// The NLopt backends leave two-sided rows far from their bounds out of a run and check them
// afterwards (nlopt.screen_margin): a row left out at the start that the optimum needs must join.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pemo/core/error.hpp"
#include "pemo/solvers/registry.hpp"
#include "solvers_test_problems.hpp"

namespace pemo::solvers {
namespace {

// min (x0 - 3)^2 + (x1 - 3)^2 with x0 in [-10, 1] (active at the optimum (1, 3)) and
// `far` rows x0 + k x1 in [-1000, 1000] that stay inactive, from (-4, 0): every row starts
// within a fifth of its half width of its center, so with the default margin 0.5 none is
// carried in the first run.
test::ProblemSpec activeRowLeftOutAtStart(int far) {
  test::ProblemSpec s;
  s.n = 2;
  s.m = 1 + far;
  s.xLower = Eigen::VectorXd::Constant(2, -100);
  s.xUpper = Eigen::VectorXd::Constant(2, 100);
  s.cLower = Eigen::VectorXd::Constant(s.m, -1000);
  s.cUpper = Eigen::VectorXd::Constant(s.m, 1000);
  s.cLower[0] = -10;
  s.cUpper[0] = 1;
  s.x0 = Eigen::Vector2d(-4, 0);
  s.jacobian.push_back({0, 0});
  for (int k = 1; k <= far; ++k) {
    s.jacobian.push_back({k, 0});
    s.jacobian.push_back({k, 1});
  }
  s.values = [far](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
    f = std::pow(x[0] - 3, 2) + std::pow(x[1] - 3, 2);
    c[0] = x[0];
    for (int k = 1; k <= far; ++k) c[k] = x[0] + k * x[1];
  };
  s.derivatives = [far](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                        Eigen::Ref<Eigen::VectorXd> jac) {
    g << 2 * (x[0] - 3), 2 * (x[1] - 3);
    jac[0] = 1;
    for (int k = 1; k <= far; ++k) {
      jac[2 * k - 1] = 1;
      jac[2 * k] = k;
    }
  };
  return s;
}

// max x on [-100, 100] with tanh(x) in [-0.9, 0.5], from x = 0, where the row is left out: the
// first run goes to x = 100, where tanh is flat (its derivative rounds to 0), so a run continued
// from there cannot get back. The optimum is x = atanh(0.5).
test::ProblemSpec flatWhereTheFirstRunEnds() {
  test::ProblemSpec s;
  s.n = 1;
  s.m = 1;
  s.xLower = Eigen::VectorXd::Constant(1, -100);
  s.xUpper = Eigen::VectorXd::Constant(1, 100);
  s.cLower = Eigen::VectorXd::Constant(1, -0.9);
  s.cUpper = Eigen::VectorXd::Constant(1, 0.5);
  s.x0 = Eigen::VectorXd::Zero(1);
  s.jacobian = {{0, 0}};
  s.values = [](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
    f = -x[0];
    c[0] = std::tanh(x[0]);
  };
  s.derivatives = [](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                     Eigen::Ref<Eigen::VectorXd> jac) {
    g[0] = -1;
    jac[0] = 1 - std::pow(std::tanh(x[0]), 2);
  };
  return s;
}

// max x0 + x1 (a linear f, as a time-optimal one) on the disk x0^2 + x1^2 <= 4 (one-sided, so
// always carried) with x0 in [-1, 1] (two-sided, left out at the start (0, 0), its center). The
// optimum is (1, sqrt(3)); left alone, the first run heads for (sqrt(2), sqrt(2)).
test::ProblemSpec linearCostPastALeftOutRow() {
  test::ProblemSpec s = test::boxedSpec(2, 2, -10, 10);
  s.cLower = Eigen::Vector2d(-HUGE_VAL, -1);
  s.cUpper = Eigen::Vector2d(4, 1);
  s.x0 = Eigen::VectorXd::Zero(2);
  s.jacobian = {{0, 0}, {0, 1}, {1, 0}};
  s.values = [](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
    f = -x[0] - x[1];
    c << x.squaredNorm(), x[0];
  };
  s.derivatives = [](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                     Eigen::Ref<Eigen::VectorXd> jac) {
    g << -1, -1;
    jac << 2 * x[0], 2 * x[1], 1;
  };
  s.hessian = {{0, 0}, {1, 1}};
  s.hessianValues = [](const Eigen::VectorXd&, double, const Eigen::VectorXd& lambda,
                       Eigen::Ref<Eigen::VectorXd> h) { h.setConstant(2 * lambda[0]); };
  return s;
}

// With a linear f nothing but the rows bounds SLSQP's steps, so a run ends at the first iterate
// that violates a row it leaves out, and the next run carries that row. Without a Hessian pemo
// cannot tell that f is linear, and the first run goes on past the row to its own end.
TEST(SolversSlsqpScreen, WithALinearCostARunEndsWhereItCrossesARowItLeavesOut) {
  int past[2] = {0, 0};
  for (const bool hessian : {true, false}) {
    test::SpecProblem problem(linearCostPastALeftOutRow());
    problem.useHessian = hessian;
    SolverOptions options;
    int& count = past[hessian ? 0 : 1];
    options.onIteration = [&count](const IterationInfo& it) {
      if (it.x != nullptr && (*it.x)[0] > 1 + 1e-6) ++count;
      return true;
    };
    const SolveResult result = makeSolver("slsqp")->solve(problem, options);
    ASSERT_TRUE(result.success()) << toString(result.status) << " " << result.message;
    EXPECT_NEAR(result.x[0], 1.0, 1e-6);
    EXPECT_NEAR(result.x[1], std::sqrt(3.0), 1e-5);
  }
  EXPECT_LE(past[0], 2);
  EXPECT_GT(past[1], past[0]);
}

// With a linear f SLSQP also stops each run at the first iterate pemo certifies: its own tests
// watch the change of f and x, and with a tolerance of 1e-14 it would run on past that iterate.
// So there the tolerance changes neither where it stops nor how many iterations it takes.
// Without a Hessian pemo cannot tell that f is linear, and the tight run goes on.
TEST(SolversSlsqpScreen, WithALinearCostEveryRunStopsAtTheFirstCertifiedIterate) {
  for (const bool hessian : {true, false}) {
    SCOPED_TRACE(hessian ? "with a Hessian" : "without");
    SolveResult results[2];
    int k = 0;
    for (const double tolerance : {1e-8, 1e-14}) {
      test::SpecProblem problem(linearCostPastALeftOutRow());
      problem.useHessian = hessian;
      SolverOptions options;
      options.tolerance = tolerance;
      results[k++] = makeSolver("slsqp")->solve(problem, options);
      ASSERT_TRUE(results[k - 1].success()) << results[k - 1].message;
    }
    const bool certifiedStop = results[1].message.find("certifies") != std::string::npos;
    EXPECT_EQ(certifiedStop, hessian) << results[1].message;
    if (hessian) {
      EXPECT_EQ(results[1].iterations, results[0].iterations);
    } else {
      EXPECT_GT(results[1].iterations, results[0].iterations);
    }
  }
}

class SolversNloptScreen : public ::testing::TestWithParam<std::string> {};

TEST(SolversSlsqpScreen, ARunThatEndsInfeasibleAfterRowsJoinedStartsAgainWithEveryRow) {
  test::SpecProblem problem(flatWhereTheFirstRunEnds());
  SolverOptions options;
  const SolveResult result = makeSolver("slsqp")->solve(problem, options);
  ASSERT_TRUE(result.success()) << toString(result.status) << " " << result.message;
  EXPECT_NEAR(result.x[0], std::atanh(0.5), 1e-5);
}

TEST_P(SolversNloptScreen, ARowLeftOutAtTheStartJoinsWhenTheOptimumNeedsIt) {
  for (const char* margin : {"0.5", "0.05", "1", "0"}) {
    SCOPED_TRACE(std::string("screen_margin ") + margin);
    test::SpecProblem problem(activeRowLeftOutAtStart(20));
    SolverOptions options;
    options.backendOptions["nlopt.screen_margin"] = margin;
    const SolveResult result = makeSolver(GetParam())->solve(problem, options);
    // MMA and CCSAQ stop on small changes of f and x before pemo's certificate holds (see
    // SolversShared); what this test checks is that the left-out row joins the run.
    const bool slsqp = std::string(GetParam()) == "slsqp";
    ASSERT_TRUE(result.success() || (!slsqp && result.status == SolveStatus::NotOptimal))
        << toString(result.status) << " " << result.backendMessage;
    EXPECT_NEAR(result.x[0], 1.0, 1e-5);
    EXPECT_NEAR(result.x[1], 3.0, 1e-4);
    EXPECT_LE(result.maxViolation, options.constraintTolerance);
  }
}

TEST_P(SolversNloptScreen, AllRunsShareOneIterationBudget) {
  test::SpecProblem problem(activeRowLeftOutAtStart(20));
  SolverOptions options;
  options.maxIterations = 4;
  const SolveResult result = makeSolver(GetParam())->solve(problem, options);
  EXPECT_LE(result.iterations, 4);
  EXPECT_EQ(result.status, SolveStatus::IterationLimit) << result.backendMessage;
}

TEST_P(SolversNloptScreen, AMarginOutsideZeroToOneIsAnInputError) {
  for (const char* margin : {"-0.1", "1.5", "nan", "half"}) {
    SolverOptions options;
    options.backendOptions["nlopt.screen_margin"] = margin;
    test::SpecProblem problem(activeRowLeftOutAtStart(1));
    EXPECT_THROW(makeSolver(GetParam())->solve(problem, options), InputError) << margin;
  }
}

INSTANTIATE_TEST_SUITE_P(Nlopt, SolversNloptScreen, ::testing::Values("slsqp", "mma", "ccsaq"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace pemo::solvers
