// The caching layer between backends and problems, and the test problems' own derivatives.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "pemo/solvers/evaluator.hpp"
#include "solvers_test_problems.hpp"

namespace pemo::solvers {
namespace {

using test::SpecProblem;

TEST(SolversEvaluator, ValuesAndDerivativesAreEachComputedOncePerPoint) {
  SpecProblem problem(test::hs071().spec);
  SolverOptions options;
  Evaluator evaluator(problem, options);
  const Eigen::Vector4d x(1.0, 2.0, 3.0, 4.0);
  double f = 0.0;
  Eigen::VectorXd c(2), g(4), j(8);

  ASSERT_TRUE(evaluator.objective(x.data(), f));
  ASSERT_TRUE(evaluator.constraints(x.data(), c.data()));
  ASSERT_TRUE(evaluator.objective(x.data(), f));
  EXPECT_EQ(problem.valueCalls, 1);
  EXPECT_EQ(problem.derivativeCalls, 0) << "values must not trigger derivatives";
  EXPECT_DOUBLE_EQ(f, 1.0 * 4.0 * 6.0 + 3.0);
  EXPECT_DOUBLE_EQ(c[0], 24.0);
  EXPECT_DOUBLE_EQ(c[1], 30.0);

  ASSERT_TRUE(evaluator.jacobianValues(x.data(), j.data()));
  ASSERT_TRUE(evaluator.gradient(x.data(), g.data()));
  EXPECT_EQ(problem.derivativeCalls, 1);
  EXPECT_DOUBLE_EQ(g[3], 6.0);
  EXPECT_DOUBLE_EQ(j[4], 2.0);

  // Derivatives at a new point without values there, then values: independent caches.
  const Eigen::Vector4d y(1.0, 2.0, 3.0, 4.5);
  ASSERT_TRUE(evaluator.gradient(y.data(), g.data()));
  EXPECT_EQ(problem.derivativeCalls, 2);
  EXPECT_EQ(problem.valueCalls, 1);
  ASSERT_TRUE(evaluator.constraints(y.data(), c.data()));
  EXPECT_EQ(problem.valueCalls, 2);
  // Back to x: only the latest point is cached.
  ASSERT_TRUE(evaluator.objective(x.data(), f));
  EXPECT_EQ(problem.valueCalls, 3);

  const EvaluationCounts& counts = evaluator.counts();
  EXPECT_EQ(counts.objective, 3);
  EXPECT_EQ(counts.constraints, 2);
  EXPECT_EQ(counts.gradient, 2);
  EXPECT_EQ(counts.jacobian, 1);
  EXPECT_EQ(counts.valueCalls, 3);
  EXPECT_EQ(counts.derivativeCalls, 2);
}

TEST(SolversEvaluator, NonFiniteOutputNamesTheFunctionAndLatches) {
  test::ProblemSpec spec = test::hs071().spec;
  spec.values = [](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
    f = x.sum();
    c << 1.0, x[0] > 1.5 ? std::numeric_limits<double>::quiet_NaN() : 0.0;
  };
  SpecProblem problem(spec);
  SolverOptions options;
  Evaluator evaluator(problem, options);
  double f = 0.0;
  Eigen::VectorXd c(2);
  const Eigen::Vector4d good(1, 1, 1, 1), bad(2, 1, 1, 1);
  EXPECT_TRUE(evaluator.objective(good.data(), f));
  EXPECT_FALSE(evaluator.objective(bad.data(), f));
  EXPECT_EQ(evaluator.stopReason(), StopReason::NonFinite);
  EXPECT_EQ(evaluator.stopMessage(), "constraints returned NaN at entry 1");
  // After a stop nothing reaches the problem any more, not even at a good point.
  EXPECT_FALSE(evaluator.objective(good.data(), f));
  EXPECT_FALSE(evaluator.iterationDone(1));
  EXPECT_EQ(problem.valueCalls, 2);
}

TEST(SolversEvaluator, GradientInfIsNamed) {
  test::ProblemSpec spec = test::hs035().spec;
  spec.derivatives = [](const Eigen::VectorXd&, Eigen::Ref<Eigen::VectorXd> g,
                        Eigen::Ref<Eigen::VectorXd> j) {
    g << 0.0, -std::numeric_limits<double>::infinity(), 0.0;
    j.setZero();
  };
  SpecProblem problem(spec);
  SolverOptions options;
  Evaluator evaluator(problem, options);
  Eigen::VectorXd g(3);
  EXPECT_FALSE(evaluator.gradient(spec.x0.data(), g.data()));
  EXPECT_EQ(evaluator.stopMessage(), "gradient returned Inf at entry 1");
}

TEST(SolversEvaluator, MaxViolationCoversBoundsAndBothConstraintSides) {
  SpecProblem problem(test::hs071().spec);  // 1 <= x <= 5, c0 >= 25, c1 == 40
  SolverOptions options;
  Evaluator evaluator(problem, options);
  EXPECT_DOUBLE_EQ(evaluator.maxViolation(Eigen::Vector4d(1, 2, 3, 4), Eigen::Vector2d(25, 40)),
                   0.0);
  EXPECT_DOUBLE_EQ(evaluator.maxViolation(Eigen::Vector4d(0.5, 2, 3, 4), Eigen::Vector2d(25, 40)),
                   0.5);
  EXPECT_DOUBLE_EQ(evaluator.maxViolation(Eigen::Vector4d(1, 2, 3, 5.25), Eigen::Vector2d(30, 40)),
                   0.25);
  EXPECT_DOUBLE_EQ(evaluator.maxViolation(Eigen::Vector4d(1, 2, 3, 4), Eigen::Vector2d(24, 40)),
                   1.0);
  EXPECT_DOUBLE_EQ(evaluator.maxViolation(Eigen::Vector4d(1, 2, 3, 4), Eigen::Vector2d(25, 42)),
                   2.0);
  EXPECT_DOUBLE_EQ(evaluator.maxViolation(Eigen::Vector4d(1, 2, 3, 4), Eigen::Vector2d(25, 37)),
                   3.0);
}

TEST(SolversEvaluator, CallbackStopAndTimeLimitSetTheReason) {
  SpecProblem problem(test::hs035().spec);
  SolverOptions options;
  options.onIteration = [](const IterationInfo& info) { return info.iteration < 2; };
  Evaluator evaluator(problem, options);
  EXPECT_TRUE(evaluator.iterationDone(1));
  EXPECT_FALSE(evaluator.iterationDone(2));
  EXPECT_EQ(evaluator.stopReason(), StopReason::UserStop);

  SolverOptions timed;
  timed.maxWallTime = 1e-9;
  Evaluator late(problem, timed);
  while (late.elapsed() <= 1e-9) {
  }
  EXPECT_FALSE(late.iterationDone(1));
  EXPECT_EQ(late.stopReason(), StopReason::TimeLimit);
}

// The callback sees the point its objective and violation belong to: none before the first
// evaluation, then the latest evaluated x.
TEST(SolversEvaluator, CallbackSeesTheLatestEvaluatedPoint) {
  SpecProblem problem(test::hs035().spec);
  SolverOptions options;
  std::vector<Eigen::VectorXd> seen;
  int withoutPoint = 0;
  options.onIteration = [&](const IterationInfo& info) {
    if (info.x)
      seen.push_back(*info.x);
    else
      ++withoutPoint;
    return true;
  };
  Evaluator evaluator(problem, options);
  EXPECT_TRUE(evaluator.iterationDone(0));
  const Eigen::Vector3d a(0.5, 0.25, 0.75), b(1.0, 0.5, 0.25);
  double f = 0.0;
  ASSERT_TRUE(evaluator.objective(a.data(), f));
  EXPECT_TRUE(evaluator.iterationDone(1));
  ASSERT_TRUE(evaluator.objective(b.data(), f));
  EXPECT_TRUE(evaluator.iterationDone(2));
  EXPECT_EQ(withoutPoint, 1);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0], a);
  EXPECT_EQ(seen[1], b);
}

// The shared test problems are only as good as their derivatives: check them all against
// central differences at a few points inside the bounds.
void expectDerivativesMatchFiniteDifferences(test::ProblemSpec spec, const std::string& name) {
  const int n = spec.n;
  const int m = spec.m;
  const double h = 1e-6;
  Eigen::VectorXd x = spec.x0;
  for (int trial = 0; trial < 3; ++trial) {
    for (int i = 0; i < n; ++i) x[i] = spec.x0[i] + 0.1 * (trial + 1) * std::sin(1.0 + i + trial);
    Eigen::VectorXd grad(n), jacValues(static_cast<Eigen::Index>(spec.jacobian.size()));
    spec.derivatives(x, grad, jacValues);
    Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(m, n);
    for (std::size_t k = 0; k < spec.jacobian.size(); ++k) {
      jac(spec.jacobian[k].row, spec.jacobian[k].col) = jacValues[static_cast<Eigen::Index>(k)];
    }
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd xp = x, xm = x, cp(m), cm(m);
      xp[i] += h;
      xm[i] -= h;
      double fp = 0.0, fm = 0.0;
      spec.values(xp, fp, cp);
      spec.values(xm, fm, cm);
      EXPECT_NEAR(grad[i], (fp - fm) / (2 * h), 1e-6 * std::max(1.0, std::abs(grad[i])))
          << name << " df/dx" << i;
      for (int r = 0; r < m; ++r) {
        EXPECT_NEAR(jac(r, i), (cp[r] - cm[r]) / (2 * h), 1e-6 * std::max(1.0, std::abs(jac(r, i))))
            << name << " dc" << r << "/dx" << i;
      }
    }
  }
}

TEST(SolversTestProblems, DerivativesMatchCentralDifferences) {
  for (const test::KnownProblem& p : test::knownProblems()) {
    expectDerivativesMatchFiniteDifferences(p.spec, p.name);
  }
  expectDerivativesMatchFiniteDifferences(test::infeasible(), "infeasible");
}

TEST(SolversTestProblems, Hs071HessianMatchesCentralDifferencesOfTheLagrangianGradient) {
  const test::ProblemSpec spec = test::hs071().spec;
  const Eigen::Vector4d x(1.3, 4.1, 3.7, 1.9);
  const Eigen::Vector2d lambda(0.7, -1.3);
  const double sigma = 0.8;
  auto lagrangianGradient = [&](const Eigen::VectorXd& at) {
    Eigen::VectorXd g(4), j(8);
    spec.derivatives(at, g, j);
    Eigen::Map<const Eigen::Matrix<double, 2, 4, Eigen::RowMajor>> jac(j.data());
    return Eigen::VectorXd(sigma * g + jac.transpose() * lambda);
  };
  Eigen::VectorXd h(static_cast<Eigen::Index>(spec.hessian.size()));
  spec.hessianValues(x, sigma, lambda, h);
  const double step = 1e-6;
  for (std::size_t k = 0; k < spec.hessian.size(); ++k) {
    const int r = spec.hessian[k].row, c = spec.hessian[k].col;
    Eigen::VectorXd xp = x, xm = x;
    xp[c] += step;
    xm[c] -= step;
    const double fd = (lagrangianGradient(xp)[r] - lagrangianGradient(xm)[r]) / (2 * step);
    EXPECT_NEAR(h[static_cast<Eigen::Index>(k)], fd, 1e-6) << "H(" << r << "," << c << ")";
  }
}

TEST(SolversEvaluator, AStopWhenCertifiedStopsAtAFeasibleStationaryIterateOnly) {
  const test::KnownProblem known = test::hs071();
  ASSERT_EQ(known.xStar.size(), 4);
  SpecProblem problem(known.spec);
  SolverOptions options;
  Eigen::VectorXd c(2), g(4);
  double f = 0.0;
  const auto visit = [&](Evaluator& evaluator, const Eigen::VectorXd& x) {
    EXPECT_TRUE(evaluator.objective(x.data(), f));
    EXPECT_TRUE(evaluator.constraints(x.data(), c.data()));
    EXPECT_TRUE(evaluator.gradient(x.data(), g.data()));
  };
  {
    Evaluator evaluator(problem, options);
    evaluator.setStopWhenCertified(true);
    const Eigen::Vector4d feasible(1.2, 4.5, 3.9, std::sqrt(3.1));  // x·x = 40, product 37
    visit(evaluator, feasible);
    EXPECT_TRUE(evaluator.iterationDone(1)) << "a feasible point that is not stationary";
    EXPECT_EQ(evaluator.stopReason(), StopReason::None);
  }
  Evaluator evaluator(problem, options);
  evaluator.setStopWhenCertified(true);
  const Eigen::Vector4d infeasible(1.0, 5.0, 3.5, 1.5);  // x·x = 40.5, not 40
  visit(evaluator, infeasible);
  EXPECT_TRUE(evaluator.iterationDone(1));
  const Eigen::VectorXd optimum = known.xStar;
  visit(evaluator, optimum);
  EXPECT_FALSE(evaluator.iterationDone(2));
  EXPECT_EQ(evaluator.stopReason(), StopReason::Certified) << evaluator.stopMessage();
  EXPECT_EQ(evaluator.certifiedPoint(), optimum);
}

}  // namespace
}  // namespace pemo::solvers
