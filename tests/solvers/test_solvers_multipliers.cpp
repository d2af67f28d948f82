// Multipliers: what a backend returns (SolveResult's sign convention) and what it does with a
// dual start.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pemo/solvers/registry.hpp"
#include "solvers_test_problems.hpp"

namespace pemo::solvers {
namespace {

using test::KnownProblem;
using test::SpecProblem;

// ∇f(x) + J(x)ᵀ λ + z, the residual of stationarity in SolveResult's convention.
Eigen::VectorXd stationarity(const test::ProblemSpec& spec, const SolveResult& r) {
  Eigen::VectorXd grad(spec.n);
  Eigen::VectorXd jac(static_cast<Eigen::Index>(spec.jacobian.size()));
  spec.derivatives(r.x, grad, jac);
  Eigen::VectorXd residual = grad + r.boundMultipliers;
  for (std::size_t k = 0; k < spec.jacobian.size(); ++k)
    residual[spec.jacobian[k].col] +=
        jac[static_cast<Eigen::Index>(k)] * r.constraintMultipliers[spec.jacobian[k].row];
  return residual;
}

TEST(SolversIpopt, MultipliersSatisfyStationarityOnEveryKnownProblem) {
  for (const KnownProblem& known : test::knownProblems()) {
    SpecProblem problem(known.spec);
    const SolveResult r = makeSolver("ipopt")->solve(problem, {});
    ASSERT_TRUE(r.success()) << known.name << ": " << r.backendMessage;
    ASSERT_EQ(r.constraintMultipliers.size(), known.spec.m) << known.name;
    ASSERT_EQ(r.boundMultipliers.size(), known.spec.n) << known.name;
    const Eigen::VectorXd residual = stationarity(known.spec, r);
    EXPECT_LE(residual.lpNorm<Eigen::Infinity>(), 1e-6)
        << known.name << ": " << residual.transpose();
  }
}

TEST(SolversIpopt, MultiplierSignsFollowTheActiveSide) {
  // HS071 at its optimum: x0 sits on its lower bound 1, row 0 (x0 x1 x2 x3 >= 25) on its lower
  // side, row 1 is the equality |x|^2 = 40. Ipopt's own example prints z_L[0] = 1.0879,
  // lambda = (-0.5522, 0.1615).
  SpecProblem problem(test::hs071().spec);
  const SolveResult r = makeSolver("ipopt")->solve(problem, {});
  ASSERT_EQ(r.status, SolveStatus::Solved) << r.backendMessage;
  EXPECT_NEAR(r.boundMultipliers[0], -1.08787, 1e-4) << "lower bound active: z < 0";
  for (int i = 1; i < 4; ++i) EXPECT_NEAR(r.boundMultipliers[i], 0.0, 1e-6) << "inactive " << i;
  EXPECT_NEAR(r.constraintMultipliers[0], -0.552294, 1e-4) << "lower side active: lambda < 0";
  EXPECT_NEAR(r.constraintMultipliers[1], 0.161469, 1e-4);

  // The upper side: many_inequalities ends on the facet a . x <= 1 at pi/4 (row 50).
  SpecProblem facet(test::manyInequalities().spec);
  const SolveResult f = makeSolver("ipopt")->solve(facet, {});
  ASSERT_TRUE(f.success()) << f.backendMessage;
  EXPECT_GT(f.constraintMultipliers[50], 1.0) << "upper side active: lambda > 0";
}

TEST(SolversNlopt, SlsqpReturnsNoMultipliersAndIgnoresADualStart) {
  const KnownProblem known = test::hs071();
  SpecProblem cold(known.spec);
  const SolveResult first = makeSolver("slsqp")->solve(cold, {});
  ASSERT_TRUE(first.success()) << first.backendMessage;
  EXPECT_EQ(first.constraintMultipliers.size(), 0);
  EXPECT_EQ(first.boundMultipliers.size(), 0);

  DualStart dual;
  dual.constraintMultipliers = Eigen::Vector2d(-0.55, 0.16);
  dual.boundMultipliers = Eigen::Vector4d(-1.1, 0, 0, 0);
  SpecProblem again(known.spec);
  const SolveResult second = makeSolver("slsqp")->solve(again, {}, dual);
  EXPECT_EQ(second.iterations, first.iterations);
  EXPECT_EQ(second.x, first.x);
}

TEST(SolversIpopt, WarmStartFromItsOwnSolutionTakesFarFewerIterations) {
  // HS071 with its exact Hessian, so that nothing but the start differs between the solves. The
  // pushes are made tiny here (pemo's, at least 1e-4, suit refinement rounds, whose start is not
  // optimal) so that the start stays at the solution.
  const KnownProblem known = test::hs071();
  SpecProblem cold(known.spec);
  cold.useHessian = true;
  const SolveResult first = makeSolver("ipopt")->solve(cold, {});
  ASSERT_EQ(first.status, SolveStatus::Solved) << first.backendMessage;

  test::ProblemSpec restart = known.spec;
  restart.x0 = first.x;
  SolverOptions tight;
  tight.backendOptions["ipopt.warm_start_bound_push"] = "1e-9";
  tight.backendOptions["ipopt.warm_start_mult_bound_push"] = "1e-9";
  tight.backendOptions["ipopt.warm_start_slack_bound_push"] = "1e-9";
  const auto solveFrom = [&](const DualStart& dual) {
    SpecProblem problem(restart);
    problem.useHessian = true;
    return makeSolver("ipopt")->solve(problem, tight, dual);
  };
  const SolveResult warm = solveFrom({first.constraintMultipliers, first.boundMultipliers});
  const SolveResult zeroDual =
      solveFrom({Eigen::VectorXd::Zero(known.spec.m), Eigen::VectorXd::Zero(known.spec.n)});
  const SolveResult primalOnly = solveFrom({});
  ASSERT_EQ(warm.status, SolveStatus::Solved) << warm.backendMessage;
  EXPECT_NEAR(warm.objective, first.objective, 1e-7);
  EXPECT_LE(warm.iterations, 2) << "cold " << first.iterations << ", x alone "
                                << primalOnly.iterations << ", x with zero multipliers "
                                << zeroDual.iterations;
  EXPECT_GE(zeroDual.iterations, 2 * warm.iterations + 2) << "the multipliers must matter";
}

// HS071 solved cold with its exact Hessian, and a warm start from that solution with options.
struct WarmFromSolution {
  SolveResult cold;
  SolveResult solve(const SolverOptions& options) const {
    test::ProblemSpec restart = test::hs071().spec;
    restart.x0 = cold.x;
    SpecProblem problem(restart);
    problem.useHessian = true;
    return makeSolver("ipopt")->solve(problem, options,
                                      {cold.constraintMultipliers, cold.boundMultipliers});
  }
};

WarmFromSolution hs071Solved() {
  SpecProblem cold(test::hs071().spec);
  cold.useHessian = true;
  return {makeSolver("ipopt")->solve(cold, {})};
}

// The warm start from HS071's solution with pemo's options reaches the same optimum in fewer
// iterations than with `other`.
void expectFewerIterationsThan(const SolverOptions& other) {
  const WarmFromSolution warm = hs071Solved();
  ASSERT_EQ(warm.cold.status, SolveStatus::Solved) << warm.cold.backendMessage;
  const SolveResult pemo = warm.solve({});
  const SolveResult them = warm.solve(other);
  ASSERT_EQ(pemo.status, SolveStatus::Solved) << pemo.backendMessage;
  ASSERT_EQ(them.status, SolveStatus::Solved) << them.backendMessage;
  EXPECT_NEAR(pemo.objective, warm.cold.objective, 1e-7);
  EXPECT_LT(pemo.iterations, them.iterations) << "cold " << warm.cold.iterations;
}

TEST(SolversIpopt, WarmStartPushFollowsTheStartsViolation) {
  // pemo's pushes follow the start's violation: from HS071's own solution (violation ~1e-9) they
  // are at their floor, 1e-4, which takes fewer iterations than every push at the ceiling, 1e-2,
  // which a start as far off as a first refinement round's gets.
  SolverOptions ceiling;
  for (const char* name :
       {"warm_start_bound_push", "warm_start_bound_frac", "warm_start_slack_bound_push",
        "warm_start_slack_bound_frac", "warm_start_mult_bound_push"})
    ceiling.backendOptions[std::string("ipopt.") + name] = "1e-2";
  expectFewerIterationsThan(ceiling);
}

TEST(SolversIpopt, WarmStartBeginsOnTheLastBarrierOfTheTolerance) {
  // A warm start's barrier is the one a cold solve ends on (tolerance / 11): no iterations on a
  // larger one first, as with 1e-8, ten times that.
  SolverOptions larger;
  larger.backendOptions["ipopt.mu_init"] = "1e-8";
  expectFewerIterationsThan(larger);
}

TEST(SolversEveryBackendDual, DualStartOfTheWrongSizeIsRejectedBeforeTheBackendRuns) {
  for (const std::string& name : solverNames()) {
    SpecProblem problem(test::hs035().spec);
    DualStart dual;
    dual.constraintMultipliers = Eigen::VectorXd::Zero(2);  // m = 1
    dual.boundMultipliers = Eigen::VectorXd::Zero(3);
    const SolveResult r = makeSolver(name)->solve(problem, {}, dual);
    EXPECT_EQ(r.status, SolveStatus::InvalidProblem) << name;
    EXPECT_NE(r.message.find("dual start"), std::string::npos) << name << ": " << r.message;
    EXPECT_EQ(problem.valueCalls, 0) << name;
  }
}

}  // namespace
}  // namespace pemo::solvers
