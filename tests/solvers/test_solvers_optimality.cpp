// The optimality certificate: it holds at known optima with known multipliers, fails at feasible
// points that are not stationary, exposes wrong-sign multipliers, and decides a backend's status.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <Eigen/LU>

#include "pemo/solvers/optimality.hpp"
#include "pemo/solvers/registry.hpp"
#include "solvers_test_problems.hpp"

namespace pemo::solvers {
namespace {

using test::KnownProblem;
using test::SpecProblem;

constexpr double kInf = std::numeric_limits<double>::infinity();

KktPoint pointOf(const test::ProblemSpec& spec, const Eigen::VectorXd& x) {
  SpecProblem problem(spec);
  return evaluateKktPoint(problem, x);
}

// min (x - target)^2 subject to x <= 3, one variable, one row.
test::ProblemSpec shiftedSquare(double target) {
  test::ProblemSpec s;
  s.n = 1;
  s.m = 1;
  s.xLower = Eigen::VectorXd::Constant(1, -kInf);
  s.xUpper = Eigen::VectorXd::Constant(1, kInf);
  s.cLower = Eigen::VectorXd::Constant(1, -kInf);
  s.cUpper = Eigen::VectorXd::Constant(1, 3.0);
  s.x0 = Eigen::VectorXd::Zero(1);
  s.jacobian = test::denseStructure(1, 1);
  s.values = [target](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
    f = (x[0] - target) * (x[0] - target);
    c[0] = x[0];
  };
  s.derivatives = [target](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                           Eigen::Ref<Eigen::VectorXd> j) {
    g[0] = 2 * (x[0] - target);
    j[0] = 1.0;
  };
  return s;
}

TEST(SolversOptimality, LeastSquaresCertifiesEveryKnownOptimum) {
  for (const KnownProblem& known : test::knownProblems()) {
    if (known.xStar.size() == 0) continue;
    // The references are given to 1e-7 or better; the check is relative to the gradient scale.
    OptimalityTolerances tolerances;
    tolerances.stationarity = 1e-5;
    const Optimality o = checkLeastSquares(pointOf(known.spec, known.xStar), tolerances);
    EXPECT_TRUE(o.certified) << known.name << ": " << o.describe();
    EXPECT_EQ(o.multipliers, MultiplierSource::LeastSquares);
  }
}

TEST(SolversOptimality, LeastSquaresMultipliersMatchTheKktSolution) {
  // equality_least_squares: the KKT system [2AᵀA Cᵀ; C 0] (x, λ) = (2Aᵀb, d) gives λ directly
  // in SolveResult's convention (∇f + Cᵀλ = 0).
  const KnownProblem known = test::equalityLeastSquares();
  const KktPoint p = pointOf(known.spec, known.xStar);
  Eigen::MatrixXd C(2, 4);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 4; ++c) C(r, c) = p.jacobian[r * 4 + c];
  const Eigen::VectorXd lambda = (C * C.transpose()).lu().solve(-C * p.gradient);
  const Optimality o = checkLeastSquares(p, {});
  ASSERT_TRUE(o.certified) << o.describe();
  EXPECT_NEAR(o.constraintMultipliers[0], lambda[0], 1e-8);
  EXPECT_NEAR(o.constraintMultipliers[1], lambda[1], 1e-8);
  EXPECT_EQ(o.activeRows, 2);
}

TEST(SolversOptimality, FeasibleButNotStationaryIsRefused) {
  // hs035's start is feasible and strictly inside: nothing is active, and ∇f != 0.
  const KnownProblem known = test::hs035();
  const Optimality o = checkLeastSquares(pointOf(known.spec, known.spec.x0), {});
  EXPECT_FALSE(o.certified);
  EXPECT_GT(o.stationarity, 0.1) << o.describe();
  EXPECT_NE(o.failure().find("stationarity"), std::string::npos) << o.failure();
  EXPECT_EQ(o.activeRows, 0);
}

TEST(SolversOptimality, AWrongSignMultiplierIsAFailureNotHidden) {
  // At x = 3 the row x <= 3 is active, but f = (x - 2)^2 increases outwards: only λ = -2 < 0
  // would make the point stationary, which is the lower side's sign.
  const KktPoint p = pointOf(shiftedSquare(2.0), Eigen::VectorXd::Constant(1, 3.0));
  const Optimality ls = checkLeastSquares(p, {});
  EXPECT_FALSE(ls.certified);
  EXPECT_NEAR(ls.stationarity, 1.0, 1e-12) << ls.describe();
  EXPECT_NEAR(ls.freeSignStationarity, 0.0, 1e-12);
  EXPECT_NE(ls.failure().find("wrong sign"), std::string::npos) << ls.failure();

  // The same multiplier handed in (as a backend might): stationary, but its sign names the
  // row's infinite lower bound.
  const Optimality given =
      checkMultipliers(p, Eigen::VectorXd::Constant(1, -2.0), Eigen::VectorXd::Zero(1), {});
  EXPECT_LE(given.stationarity, 1e-12);
  EXPECT_NEAR(given.sign, 1.0, 1e-12) << given.describe();
  EXPECT_FALSE(given.certified);
  EXPECT_NE(given.failure().find("signs"), std::string::npos) << given.failure();

  // Beyond the target the row holds with the right sign: certified with λ = 2.
  const Optimality right = checkLeastSquares(pointOf(shiftedSquare(4.0), p.x), {});
  EXPECT_TRUE(right.certified) << right.describe();
  EXPECT_NEAR(right.constraintMultipliers[0], 2.0, 1e-12);
}

TEST(SolversOptimality, ComplementarityMeasuresAMultiplierOnAnInactiveRow) {
  // x = 2.5 with target 2.55: λ = 0.1 on a row 0.5 away from its bound cancels the gradient
  // -0.1 but is not complementary: 0.1 * 0.5 / max(1, |f|).
  const KktPoint p = pointOf(shiftedSquare(2.55), Eigen::VectorXd::Constant(1, 2.5));
  const Optimality o =
      checkMultipliers(p, Eigen::VectorXd::Constant(1, 0.1), Eigen::VectorXd::Zero(1), {});
  EXPECT_LE(o.stationarity, 1e-12);
  EXPECT_NEAR(o.complementarity, 0.05, 1e-12);
  EXPECT_FALSE(o.certified);
  // The certificate then tries least squares, which finds no active row and refuses too.
  const Optimality c =
      certifyOptimality(p, Eigen::VectorXd::Constant(1, 0.1), Eigen::VectorXd::Zero(1), {});
  EXPECT_FALSE(c.certified) << c.describe();
}

TEST(SolversOptimality, SlightlyOffBackendMultipliersFallBackToLeastSquares) {
  // hs071's optimum with Ipopt's multipliers perturbed by 1e-3: they fail, least squares holds.
  const KnownProblem known = test::hs071();
  SpecProblem problem(known.spec);
  const SolveResult r = makeSolver("ipopt")->solve(problem, {});
  ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
  EXPECT_EQ(r.optimality.multipliers, MultiplierSource::Backend) << r.optimality.describe();
  const KktPoint p = pointOf(known.spec, r.x);
  const Eigen::VectorXd lambda = r.constraintMultipliers * (1 + 1e-3);
  EXPECT_FALSE(checkMultipliers(p, lambda, r.boundMultipliers, {}).certified);
  const Optimality o = certifyOptimality(p, lambda, r.boundMultipliers, {});
  EXPECT_TRUE(o.certified) << o.describe();
  EXPECT_EQ(o.multipliers, MultiplierSource::LeastSquares);
}

TEST(SolversOptimality, AnEarlyStopIsNotOptimal) {
  // SLSQP told to stop on a 10 % change of f leaves Rosenbrock's valley far from its optimum:
  // the backend says FTOL_REACHED, the point is feasible, the certificate refuses it.
  SpecProblem problem(test::rosenbrockDisk().spec);
  SolverOptions options;
  options.tolerance = 1e-1;
  options.restarts = 0;
  const SolveResult r = makeSolver("slsqp")->solve(problem, options);
  EXPECT_LE(r.maxViolation, options.constraintTolerance);
  EXPECT_EQ(r.status, SolveStatus::NotOptimal) << r.backendMessage << " " << r.message;
  EXPECT_FALSE(r.success());
  EXPECT_FALSE(r.optimality.certified);
  EXPECT_NE(r.message.find("stationarity"), std::string::npos) << r.message;
  EXPECT_TRUE(r.restarts.empty());

  // Restarted from there with tighter tolerances (1e-5, 1e-9, 1e-13), it runs on to a certified
  // optimum, with the work of every run counted.
  SpecProblem again(test::rosenbrockDisk().spec);
  options.restarts = 3;
  const SolveResult c = makeSolver("slsqp")->solve(again, options);
  ASSERT_FALSE(c.restarts.empty());
  EXPECT_DOUBLE_EQ(c.restarts[0].tolerance, 1e-5);
  EXPECT_EQ(c.restarts[0].before, r.optimality.failure());
  EXPECT_TRUE(c.success()) << c.message;
  EXPECT_TRUE(c.optimality.certified) << c.optimality.describe();
  EXPECT_NEAR(c.objective, test::rosenbrockDisk().fStar, 1e-8);
  int iterations = r.iterations;
  for (const Restart& restart : c.restarts) iterations += restart.iterations;
  EXPECT_EQ(c.iterations, iterations);
  EXPECT_GT(c.evaluations.valueCalls, r.evaluations.valueCalls);
}

}  // namespace
}  // namespace pemo::solvers
