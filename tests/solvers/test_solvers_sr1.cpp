// The SR1 element matrix behind the partitioned Hessian of the point-to-point problem.

#include <gtest/gtest.h>

#include <random>

#include "pemo/solvers/sr1_matrix.hpp"

namespace {

using pemo::solvers::Sr1Matrix;

Eigen::VectorXd randomVector(int n, std::mt19937& rng) {
  std::normal_distribution<double> d(0.0, 1.0);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = d(rng);
  return v;
}

TEST(SolversSr1, StartsAtZeroAndMeetsTheSecantConditionAfterEachUpdate) {
  std::mt19937 rng(1);
  Sr1Matrix B(5);
  EXPECT_FALSE(B.started());
  EXPECT_TRUE(B.matrix().isZero(0.0));
  for (int k = 0; k < 3; ++k) {
    const Eigen::VectorXd s = randomVector(5, rng), y = randomVector(5, rng);
    ASSERT_TRUE(B.update(s, y));
    EXPECT_LE((B.matrix() * s - y).cwiseAbs().maxCoeff(), 1e-10 * (1 + y.norm()));
    EXPECT_LE((B.matrix() - B.matrix().transpose()).cwiseAbs().maxCoeff(), 0.0);
  }
  EXPECT_TRUE(B.started());
}

// On a quadratic with an indefinite Hessian, SR1 recovers the Hessian exactly from n steps in
// general position (no line search needed), which BFGS cannot do for an indefinite matrix.
TEST(SolversSr1, RecoversAnIndefiniteQuadraticFromNSteps) {
  std::mt19937 rng(2);
  const int n = 6;
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n);
  const Eigen::MatrixXd H = A + A.transpose() - 0.5 * Eigen::MatrixXd::Identity(n, n);
  Sr1Matrix B(n);
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd s = randomVector(n, rng);
    ASSERT_TRUE(B.update(s, H * s)) << "step " << k;
  }
  EXPECT_LE((B.matrix() - H).cwiseAbs().maxCoeff(), 1e-8 * H.cwiseAbs().maxCoeff());
}

TEST(SolversSr1, SkipsAZeroStepAndAPairItAlreadyFits) {
  std::mt19937 rng(3);
  Sr1Matrix B(4);
  const Eigen::VectorXd s = randomVector(4, rng), y = randomVector(4, rng);
  EXPECT_FALSE(B.update(Eigen::VectorXd::Zero(4), y));
  EXPECT_FALSE(B.started());
  ASSERT_TRUE(B.update(s, y));
  const Eigen::MatrixXd before = B.matrix();
  EXPECT_FALSE(B.update(2.0 * s, 2.0 * y));  // r = y - Bs = 0
  EXPECT_EQ(B.matrix(), before);
}

// r nearly orthogonal to s would add a rank-one term of unbounded size: skipped.
TEST(SolversSr1, SkipsANearlyOrthogonalCorrection) {
  Sr1Matrix B(2);
  const Eigen::Vector2d s(1.0, 0.0);
  EXPECT_FALSE(B.update(s, Eigen::Vector2d(1e-12, 1.0)));
  EXPECT_TRUE(B.matrix().isZero(0.0));
  EXPECT_TRUE(B.update(s, Eigen::Vector2d(1e-6, 1.0)));
}

}  // namespace
