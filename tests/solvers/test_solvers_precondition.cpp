// SLSQP runs in variables scaled by the Lagrangian Hessian at each run's start
// (nlopt.precondition): on an ill-conditioned problem it must end at the same certified optimum
// as in the problem's own variables, in far fewer evaluations; rebuilt on the way
// (nlopt.rescale_every), in fewer still.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <Eigen/QR>

#include "pemo/core/error.hpp"
#include "pemo/solvers/registry.hpp"
#include "solvers_test_problems.hpp"

namespace pemo::solvers {
namespace {

constexpr int kN = 20;

// f = ½ (x - 3)ᵀ A (x - 3) + Σ x_i⁴ / 10⁵ with A = Q diag(10^-4 ... 10^2) Qᵀ (Q a fixed rotation)
// from x = 0, x_i in [-10, 2] (active at the optimum for some i), one row Σ x_i in [-100, 5]
// that is active and rows x_i - x_{i+1} in [-50, 50] that stay inactive:
// the curvature spans six decades and the quartic term makes it change along the way.
// A fixed rotation of R^kN.
Eigen::MatrixXd rotation() {
  Eigen::MatrixXd seed(kN, kN);
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j < kN; ++j) seed(i, j) = std::sin(1.0 + i + 7.0 * j);
  return Eigen::HouseholderQR<Eigen::MatrixXd>(seed).householderQ();
}

test::ProblemSpec illConditioned() {
  const Eigen::MatrixXd Q = rotation();
  Eigen::VectorXd eigenvalues(kN);
  for (int i = 0; i < kN; ++i) eigenvalues[i] = std::pow(10.0, -4.0 + 6.0 * i / (kN - 1));
  const Eigen::MatrixXd A = Q * eigenvalues.asDiagonal() * Q.transpose();
  test::ProblemSpec s;
  s.n = kN;
  s.m = kN;
  s.xLower = Eigen::VectorXd::Constant(kN, -10);
  s.xUpper = Eigen::VectorXd::Constant(kN, 2);
  s.cLower = Eigen::VectorXd::Constant(kN, -50);
  s.cUpper = Eigen::VectorXd::Constant(kN, 50);
  s.cLower[0] = -100;
  s.cUpper[0] = 5;
  s.x0 = Eigen::VectorXd::Zero(kN);
  for (int i = 0; i < kN; ++i) s.jacobian.push_back({0, i});
  for (int k = 1; k < kN; ++k) {
    s.jacobian.push_back({k, k - 1});
    s.jacobian.push_back({k, k});
  }
  s.values = [A](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
    const Eigen::VectorXd d = x.array() - 3.0;
    f = 0.5 * d.dot(A * d) + x.array().pow(4).sum() * 1e-5;
    c[0] = x.sum();
    for (int k = 1; k < kN; ++k) c[k] = x[k - 1] - x[k];
  };
  s.derivatives = [A](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                      Eigen::Ref<Eigen::VectorXd> jac) {
    g = A * (x.array() - 3.0).matrix() + (x.array().pow(3) * 4e-5).matrix();
    for (int i = 0; i < kN; ++i) jac[i] = 1;
    for (int k = 1; k < kN; ++k) {
      jac[kN + 2 * k - 2] = 1;
      jac[kN + 2 * k - 1] = -1;
    }
  };
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j <= i; ++j) s.hessian.push_back({i, j});
  s.hessianValues = [A](const Eigen::VectorXd& x, double objFactor, const Eigen::VectorXd&,
                        Eigen::Ref<Eigen::VectorXd> values) {
    Eigen::Index k = 0;
    for (int i = 0; i < kN; ++i)
      for (int j = 0; j <= i; ++j)
        values[k++] = objFactor * (A(i, j) + (i == j ? 1.2e-4 * x[i] * x[i] : 0.0));
  };
  return s;
}

SolveResult solveWith(const char* precondition, bool hessian) {
  test::SpecProblem problem(illConditioned());
  problem.useHessian = hessian;
  SolverOptions options;
  options.backendOptions["nlopt.precondition"] = precondition;
  return makeSolver("slsqp")->solve(problem, options);
}

TEST(SolversSlsqpPrecondition, ReachesTheSameCertifiedOptimumInFewerEvaluations) {
  const SolveResult plain = solveWith("0", true);
  const SolveResult scaled = solveWith("1", true);
  ASSERT_TRUE(plain.success()) << toString(plain.status) << " " << plain.message;
  ASSERT_TRUE(scaled.success()) << toString(scaled.status) << " " << scaled.message;
  EXPECT_TRUE(scaled.optimality.certified);
  EXPECT_EQ(scaled.optimality.activeRows, 1);  // the sum
  EXPECT_GE(scaled.optimality.activeBounds, 1);
  EXPECT_NEAR(scaled.objective, plain.objective, 1e-6 * std::abs(plain.objective));
  EXPECT_LT((scaled.x - plain.x).lpNorm<Eigen::Infinity>(), 1e-4);
  EXPECT_LE(scaled.maxViolation, 1e-6);
  // The identity start costs BFGS dozens of steps here; the scaled start a few.
  EXPECT_LT(2 * scaled.iterations, plain.iterations)
      << "scaled " << scaled.iterations << ", plain " << plain.iterations;
}

TEST(SolversSlsqpPrecondition, WithoutAHessianTheRunIsTheUnscaledOne) {
  const SolveResult plain = solveWith("0", false);
  const SolveResult scaled = solveWith("1", false);
  ASSERT_TRUE(scaled.success()) << toString(scaled.status) << " " << scaled.message;
  EXPECT_EQ(scaled.iterations, plain.iterations);
  EXPECT_EQ(scaled.x, plain.x);
}

// SLSQP on s with its Hessian, one backend option set.
SolveResult solveWithHessian(const test::ProblemSpec& s, const std::string& key, const char* value,
                             SolverOptions options = {}) {
  test::SpecProblem problem(s);
  problem.useHessian = true;
  options.backendOptions[key] = value;
  return makeSolver("slsqp")->solve(problem, options);
}

// f = 50 x² + y⁴ / 4 - y from (0, 0), one inactive row x + y in [-1000, 1000]: x starts at its
// optimum and H = diag(100, 3y²) vanishes in y there, so the map knows no curvature in y.
SolveResult solveFlatInY(const char* precondition) {
  test::ProblemSpec s;
  s.n = 2;
  s.m = 1;
  s.xLower = Eigen::VectorXd::Constant(2, -1e3);
  s.xUpper = Eigen::VectorXd::Constant(2, 1e3);
  s.cLower = Eigen::VectorXd::Constant(1, -1e3);
  s.cUpper = Eigen::VectorXd::Constant(1, 1e3);
  s.x0 = Eigen::VectorXd::Zero(2);
  s.jacobian = {{0, 0}, {0, 1}};
  s.values = [](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
    f = 50 * x[0] * x[0] + std::pow(x[1], 4) / 4 - x[1];
    c[0] = x[0] + x[1];
  };
  s.derivatives = [](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                     Eigen::Ref<Eigen::VectorXd> jac) {
    g << 100 * x[0], std::pow(x[1], 3) - 1;
    jac << 1, 1;
  };
  s.hessian = {{0, 0}, {1, 1}};
  s.hessianValues = [](const Eigen::VectorXd& x, double objFactor, const Eigen::VectorXd&,
                       Eigen::Ref<Eigen::VectorXd> values) {
    values << objFactor * 100, objFactor * 3 * x[1] * x[1];
  };
  return solveWithHessian(s, "nlopt.precondition", precondition);
}

// Where H vanishes the map keeps the problem's own metric: raised to the map's floor (1e-6 of x's
// curvature) the flat y would look nearly free, the first step would overshoot by orders of
// magnitude and the run took 19 evaluations instead of 2. Here the runs take the same steps (x
// stays at 0, y's BFGS starts from 1).
TEST(SolversSlsqpPrecondition, WhereTheHessianVanishesTheRunKeepsTheProblemsMetric) {
  const SolveResult plain = solveFlatInY("0");
  const SolveResult scaled = solveFlatInY("1");
  ASSERT_TRUE(plain.success()) << toString(plain.status) << " " << plain.message;
  ASSERT_TRUE(scaled.success()) << toString(scaled.status) << " " << scaled.message;
  EXPECT_NEAR(scaled.x[1], 1.0, 1e-6);
  EXPECT_EQ(scaled.iterations, plain.iterations);
  EXPECT_LT((scaled.x - plain.x).lpNorm<Eigen::Infinity>(), 1e-12);
}

// f = Σ w_i (e^(k u_i) - e^(3k) k u_i) / k² with u = Q x (Q the rotation above, w_i from 10^-2
// to 10^2, k = 1.5), from x = 0, one inactive row Σ x_i in [-1000, 1000]: the curvature
// Qᵀ diag(w_i e^(k u_i)) Q grows 90-fold on the way to u = 3, which a map built at the guess does
// not know and BFGS has to learn step by step (30 evaluations); a map rebuilt every 5 or 10
// evaluations hands it the curvature where the run has got to (16 and 20). Every 3 took 40: each
// run's first steps are line-searched anew.
SolveResult solveGrowingCurvature(const char* rescaleEvery) {
  constexpr double k = 1.5;
  const Eigen::MatrixXd Q = rotation();
  Eigen::VectorXd w(kN);
  for (int i = 0; i < kN; ++i) w[i] = std::pow(10.0, -2.0 + 4.0 * i / (kN - 1));
  const double e3 = std::exp(3.0 * k);
  test::ProblemSpec s;
  s.n = kN;
  s.m = 1;
  s.xLower = Eigen::VectorXd::Constant(kN, -100);
  s.xUpper = Eigen::VectorXd::Constant(kN, 100);
  s.cLower = Eigen::VectorXd::Constant(1, -1000);
  s.cUpper = Eigen::VectorXd::Constant(1, 1000);
  s.x0 = Eigen::VectorXd::Zero(kN);
  for (int i = 0; i < kN; ++i) s.jacobian.push_back({0, i});
  s.values = [=](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
    const Eigen::ArrayXd u = (Q * x).array();
    f = (w.array() * ((k * u).exp() - e3 * k * u)).sum() / (k * k);
    c[0] = x.sum();
  };
  s.derivatives = [=](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                      Eigen::Ref<Eigen::VectorXd> jac) {
    const Eigen::ArrayXd u = (Q * x).array();
    g = Q.transpose() * (w.array() * ((k * u).exp() - e3)).matrix() / k;
    jac.setOnes();
  };
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j <= i; ++j) s.hessian.push_back({i, j});
  s.hessianValues = [=](const Eigen::VectorXd& x, double objFactor, const Eigen::VectorXd&,
                        Eigen::Ref<Eigen::VectorXd> values) {
    const Eigen::ArrayXd u = (Q * x).array();
    const Eigen::MatrixXd H = Q.transpose() * (w.array() * (k * u).exp()).matrix().asDiagonal() * Q;
    Eigen::Index n = 0;
    for (int i = 0; i < kN; ++i)
      for (int j = 0; j <= i; ++j) values[n++] = objFactor * H(i, j);
  };
  return solveWithHessian(s, "nlopt.rescale_every", rescaleEvery);
}

TEST(SolversSlsqpPrecondition, ARebuiltMapReachesTheSameOptimumInFewerEvaluations) {
  const SolveResult once = solveGrowingCurvature("0");
  ASSERT_TRUE(once.success()) << toString(once.status) << " " << once.message;
  for (const char* every : {"5", "10"}) {
    const SolveResult rebuilt = solveGrowingCurvature(every);
    ASSERT_TRUE(rebuilt.success()) << toString(rebuilt.status) << " " << rebuilt.message;
    EXPECT_TRUE(rebuilt.optimality.certified);
    EXPECT_NEAR(rebuilt.objective, once.objective, 1e-6 * std::abs(once.objective));
    EXPECT_LT((rebuilt.x - once.x).lpNorm<Eigen::Infinity>(), 1e-4);
    EXPECT_LT(rebuilt.iterations, once.iterations)
        << every << " rebuilt " << rebuilt.iterations << ", once " << once.iterations;
  }
}

// f = (x - 2)² + (y - 1)² on the circle x² + y² = 1 from (-1, 0), its far side. SLSQP's steps
// leave the circle, so the guess is the only point NLopt has seen feasible when the rebuild
// watch ends a run at an iterate that meets the row to its tolerance, and NLopt returns the
// guess: the next run has to go on from the iterate, or every run starts over.
TEST(SolversSlsqpPrecondition, ARebuiltRunGoesOnFromTheIterateNotFromWhatNloptReturns) {
  test::ProblemSpec s;
  s.n = 2;
  s.m = 1;
  s.xLower = Eigen::VectorXd::Constant(2, -5);
  s.xUpper = Eigen::VectorXd::Constant(2, 5);
  s.cLower = Eigen::VectorXd::Constant(1, 1);
  s.cUpper = Eigen::VectorXd::Constant(1, 1);
  s.x0 = Eigen::Vector2d(-1, 0);
  s.jacobian = {{0, 0}, {0, 1}};
  s.values = [](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
    f = std::pow(x[0] - 2, 2) + std::pow(x[1] - 1, 2);
    c[0] = x.squaredNorm();
  };
  s.derivatives = [](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                     Eigen::Ref<Eigen::VectorXd> jac) {
    g << 2 * (x[0] - 2), 2 * (x[1] - 1);
    jac = 2 * x;
  };
  s.hessian = {{0, 0}, {1, 1}};
  s.hessianValues = [](const Eigen::VectorXd&, double objFactor, const Eigen::VectorXd& lambda,
                       Eigen::Ref<Eigen::VectorXd> values) {
    values.setConstant(2 * objFactor + 2 * lambda[0]);
  };
  SolverOptions options;
  options.maxIterations = 500;
  int atGuess = 0, repeated = 0;
  Eigen::VectorXd previous;
  options.onIteration = [&](const IterationInfo& info) {
    atGuess += *info.x == s.x0;
    repeated += previous.size() == 2 && *info.x == previous && *info.x != s.x0;
    previous = *info.x;
    return true;
  };
  const SolveResult result = solveWithHessian(s, "nlopt.rescale_every", "1", options);
  ASSERT_TRUE(result.success()) << toString(result.status) << " " << result.message;
  const Eigen::Vector2d optimum = Eigen::Vector2d(2, 1).normalized();
  EXPECT_LT((result.x - optimum).lpNorm<Eigen::Infinity>(), 1e-5);
  EXPECT_GE(repeated, 1) << "no run ended for a rebuilt map";  // a run starts where one ended
  EXPECT_EQ(atGuess, 1);
}

TEST(SolversSlsqpPrecondition, RescaleEveryTakesACountOfEvaluations) {
  for (const char* value : {"-1", "2.5", "often"}) {
    test::SpecProblem problem(illConditioned());
    SolverOptions options;
    options.backendOptions["nlopt.rescale_every"] = value;
    try {
      makeSolver("slsqp")->solve(problem, options);
      ADD_FAILURE() << value << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("nlopt.rescale_every"), std::string::npos) << e.what();
    }
  }
}

TEST(SolversSlsqpPrecondition, OnlyZeroOrOneIsAccepted) {
  for (const char* value : {"2", "-1", "0.5", "yes"}) {
    test::SpecProblem problem(illConditioned());
    SolverOptions options;
    options.backendOptions["nlopt.precondition"] = value;
    EXPECT_THROW(makeSolver("slsqp")->solve(problem, options), InputError) << value;
  }
}

}  // namespace
}  // namespace pemo::solvers
