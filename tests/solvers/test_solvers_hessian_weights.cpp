// The multipliers weighting the Hessian SLSQP's variable map is built from: at a point where
// many multipliers fit the gradient exactly, the unique regularized ones, not one that roundoff
// or the order of the rows picks.
#include <gtest/gtest.h>

#include <cmath>

#include "nlopt/hessian_weights.hpp"
#include "pemo/solvers/evaluator.hpp"
#include "solvers_test_problems.hpp"

namespace pemo::solvers {
namespace {

// f = -x0 - x1 at x = (1, 1) with rows x0 <= 1 (twice, as coinciding samples give), x1 <= 1 and
// x0 + x1 <= 2, all active: every λ >= 0 with λ0 + λ1 + λ3 = 1, λ2 + λ3 = 1 is an exact fit.
test::ProblemSpec manyExactFits() {
  test::ProblemSpec s;
  s.n = 2;
  s.m = 4;
  s.xLower = Eigen::Vector2d::Constant(-10);
  s.xUpper = Eigen::Vector2d::Constant(10);
  s.cLower = Eigen::Vector4d::Constant(-HUGE_VAL);
  s.cUpper = Eigen::Vector4d(1, 1, 1, 2);
  s.x0 = Eigen::Vector2d(1, 1);
  s.jacobian = {{0, 0}, {1, 0}, {2, 1}, {3, 0}, {3, 1}};
  s.values = [](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
    f = -x[0] - x[1];
    c << x[0], x[0], x[1], x[0] + x[1];
  };
  s.derivatives = [](const Eigen::VectorXd&, Eigen::Ref<Eigen::VectorXd> g,
                     Eigen::Ref<Eigen::VectorXd> jac) {
    g << -1, -1;
    jac.setOnes();
  };
  return s;
}

TEST(SolversSlsqpPrecondition, WeightsWhereManyMultipliersFitAreTheUniqueShortestOnes) {
  test::SpecProblem problem(manyExactFits());
  const SolverOptions options;
  Evaluator evaluator(problem, options);
  const Eigen::VectorXd x = Eigen::Vector2d(1, 1);
  double f = 0.0, violation = 0.0;
  evaluator.finalValues(x, f, violation);
  const Eigen::VectorXd lambda = detail::hessianWeights(evaluator, x, 1e-6);
  ASSERT_EQ(lambda.size(), 4);
  // The shortest exact fit in the coefficients of the unit row gradients (J_j / |J_j|), as the
  // regularization's weight goes to zero: (2, 2, 4, 3) / 7. The certificate's plain fit puts
  // everything on the row most correlated with ∇f, x0 + x1 (λ = (0, 0, 0, 1)).
  EXPECT_NEAR(lambda[0], lambda[1], 1e-14);
  const Eigen::Vector4d shortest = Eigen::Vector4d(2, 2, 4, 3) / 7.0;
  EXPECT_LT((lambda - shortest).lpNorm<Eigen::Infinity>(), 1e-3) << lambda.transpose();
}

}  // namespace
}  // namespace pemo::solvers
