// What a solve returns when an evaluation fails mid-way (a pemo::Error thrown, NaN) and when
// Ipopt gives up on feasibility: a status naming the fault and the last finite iterate.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "pemo/core/error.hpp"
#include "pemo/solvers/registry.hpp"
#include "solvers_test_problems.hpp"

namespace pemo::solvers {
namespace {

using test::SpecProblem;

class SolversEvaluationFaults : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Solver> solver() const { return makeSolver(GetParam()); }
};

// Rosenbrock on the disk, whose values hook throws a PluginError (as a failing cost plugin
// does) from its `failAt`-th call on; `lastGood` is the point of the last call that succeeded.
struct FailingRosenbrock {
  explicit FailingRosenbrock(int failAtCall) : failAt(failAtCall) {}
  int failAt;
  int calls = 0;
  Eigen::VectorXd lastGood;
  double lastGoodF = 0.0;

  test::ProblemSpec spec() {
    test::ProblemSpec s = test::rosenbrockDisk().spec;
    auto values = s.values;
    s.values = [this, values](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
      if (++calls >= failAt) throw PluginError("cost plugin 'p': running failed at t = 0.5 s");
      values(x, f, c);
      lastGood = x;
      lastGoodF = f;
    };
    return s;
  }
};

TEST_P(SolversEvaluationFaults, PemoErrorFromAHookEndsTheSolveWithItsMessage) {
  FailingRosenbrock failing(6);
  SpecProblem problem(failing.spec());
  const SolveResult result = solver()->solve(problem, {});
  EXPECT_EQ(result.status, SolveStatus::EvaluationError) << result.backendMessage;
  EXPECT_STREQ(toString(result.status), "evaluation_error");
  EXPECT_NE(result.message.find("running failed at t = 0.5 s"), std::string::npos)
      << result.message;
  EXPECT_EQ(failing.calls, 6) << "neither the backend nor pemo may call the hook again";
  // The last iterate: exactly the last point that evaluated, with its values.
  ASSERT_EQ(result.x.size(), 2);
  EXPECT_EQ(result.x, failing.lastGood);
  EXPECT_EQ(result.objective, failing.lastGoodF);
  EXPECT_TRUE(std::isfinite(result.maxViolation));
  EXPECT_NE(result.x, problem.initialGuess()) << "five evaluations should have moved x";
  EXPECT_FALSE(result.success());
}

TEST_P(SolversEvaluationFaults, PemoErrorAtTheFirstEvaluationKeepsTheStart) {
  FailingRosenbrock failing(1);
  SpecProblem problem(failing.spec());
  const SolveResult result = solver()->solve(problem, {});
  EXPECT_EQ(result.status, SolveStatus::EvaluationError);
  EXPECT_EQ(failing.calls, 1);
  ASSERT_EQ(result.x.size(), 2);
  EXPECT_TRUE(result.x.allFinite());
  EXPECT_TRUE(std::isnan(result.objective)) << "never evaluated";
}

// min (x - 3)^2 on [-10, 10] from 0, NaN beyond x = 1: the result is the last point at or
// below 1 that the backend evaluated, not the NaN trial point.
TEST_P(SolversEvaluationFaults, NanMidSolveKeepsTheLastFinitePoint) {
  test::ProblemSpec s;
  s.n = 1;
  s.xLower = Eigen::VectorXd::Constant(1, -10);
  s.xUpper = Eigen::VectorXd::Constant(1, 10);
  s.x0 = Eigen::VectorXd::Zero(1);
  double lastFinite = std::nan("");
  s.values = [&lastFinite](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd>) {
    f = x[0] > 1 ? std::numeric_limits<double>::quiet_NaN() : std::pow(x[0] - 3, 2);
    if (std::isfinite(f)) lastFinite = x[0];
  };
  s.derivatives = [](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                     Eigen::Ref<Eigen::VectorXd>) { g[0] = 2 * (x[0] - 3); };
  SpecProblem problem(s);
  const SolveResult result = solver()->solve(problem, {});
  EXPECT_EQ(result.status, SolveStatus::NumericalError);
  ASSERT_EQ(result.x.size(), 1);
  EXPECT_EQ(result.x[0], lastFinite);
  EXPECT_LE(result.x[0], 1.0);
  EXPECT_DOUBLE_EQ(result.objective, std::pow(lastFinite - 3, 2));
  EXPECT_EQ(result.boundMultipliers.size(), 0) << "multipliers of another point";
}

INSTANTIATE_TEST_SUITE_P(AllBackends, SolversEvaluationFaults, ::testing::ValuesIn(solverNames()));

// One equality row c(x) = 1 on two variables; f = |x|^2.
test::ProblemSpec oneEquality(std::function<double(const Eigen::VectorXd&)> c,
                              std::function<Eigen::RowVector2d(const Eigen::VectorXd&)> dc,
                              const Eigen::Vector2d& x0) {
  test::ProblemSpec s;
  s.n = 2;
  s.m = 1;
  s.xLower = Eigen::VectorXd::Constant(2, -10);
  s.xUpper = Eigen::VectorXd::Constant(2, 10);
  s.cLower = Eigen::VectorXd::Constant(1, 1.0);
  s.cUpper = Eigen::VectorXd::Constant(1, 1.0);
  s.x0 = x0;
  s.jacobian = test::denseStructure(1, 2);
  s.values = [c](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> values) {
    f = x.squaredNorm();
    values[0] = c(x);
  };
  s.derivatives = [dc](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                       Eigen::Ref<Eigen::VectorXd> j) {
    g = 2 * x;
    j = dc(x).transpose();
  };
  return s;
}

// |x0| + 2 = 1 has no solution, and the kink at x0 = 0 defeats Ipopt's restoration phase: after
// ~2000 iterations it is called inside itself at a point it cannot improve and gives up
// ("Restoration phase in the restoration phase failed"). A genuine failure, but slow (~7 s).
TEST(SolversIpopt, RestorationFailureAtAnInfeasiblePointIsInfeasible) {
  SpecProblem problem(oneEquality(
      [](const Eigen::VectorXd& x) { return std::abs(x[0]) + 2; },
      [](const Eigen::VectorXd& x) { return Eigen::RowVector2d(x[0] >= 0 ? 1 : -1, 0); },
      Eigen::Vector2d(0.3, 0.3)));
  const SolveResult result = makeSolver("ipopt")->solve(problem, {});
  ASSERT_EQ(result.backendMessage, "Restoration_Failed") << toString(result.status);
  EXPECT_EQ(result.status, SolveStatus::Infeasible);
  EXPECT_NE(result.message.find("restoration phase failed"), std::string::npos) << result.message;
  EXPECT_GE(result.maxViolation, 1.0) << "|x0| + 2 is at least 2";
}

// Sent into restoration at a feasible start, Ipopt aborts it at once ("called at point that is
// almost feasible"): the same status, but the point is feasible, so pemo calls it numerical.
TEST(SolversIpopt, RestorationFailureAtAFeasiblePointIsANumericalError) {
  SpecProblem problem(oneEquality([](const Eigen::VectorXd& x) { return x[0] + x[1] + 0.4; },
                                  [](const Eigen::VectorXd&) { return Eigen::RowVector2d(1, 1); },
                                  Eigen::Vector2d(0.3, 0.3)));
  SolverOptions options;
  options.backendOptions["ipopt.start_with_resto"] = "yes";
  const SolveResult result = makeSolver("ipopt")->solve(problem, options);
  ASSERT_EQ(result.backendMessage, "Restoration_Failed") << toString(result.status);
  EXPECT_EQ(result.status, SolveStatus::NumericalError);
  EXPECT_LE(result.maxViolation, 1e-12);
  EXPECT_NE(result.message.find("restoration phase failed"), std::string::npos) << result.message;
}

}  // namespace
}  // namespace pemo::solvers
