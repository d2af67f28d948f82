#include <gtest/gtest.h>

#include <cmath>

#include "pemo/core/error.hpp"
#include "pemo/spline/boundary_map.hpp"
#include "pemo/spline/initial_guess.hpp"
#include "pemo/spline/joint_trajectory.hpp"
#include "spline_test_support.hpp"

namespace pemo::spline {
namespace {

const double kPi = std::acos(-1.0);
const Eigen::Vector3d kStart(-kPi / 4, 0.0, 0.0);  // the paper's PTP task
const Eigen::Vector3d kGoal(kPi / 4, 0.0, kPi / 4);

void expectEndConditions(const JointTrajectory& trajectory) {
  const double tf = trajectory.finalTime();
  EXPECT_LT(trajectory.velocity(0.0).norm(), 1e-12);
  EXPECT_LT(trajectory.velocity(tf).norm(), 1e-12);
  EXPECT_LT(trajectory.acceleration(0.0).norm(), 1e-10);
  EXPECT_LT(trajectory.acceleration(tf).norm(), 1e-10);
}

TEST(SplineInitialGuess, DefaultIsSmoothStepInterpolantWithoutOvershoot) {
  const InitialGuess guess =
      interpolateInitialGuess(kStart, kGoal, Eigen::MatrixXd(3, 0), Eigen::VectorXd());
  ASSERT_EQ(guess.controlPoints.rows(), 3);
  ASSERT_EQ(guess.controlPoints.cols(), 20);
  ASSERT_EQ(guess.times.size(), 14);
  const JointTrajectory trajectory(BSplineBasis(4, 20), guess.controlPoints, 1.0);
  EXPECT_TRUE(trajectory.position(0.0).isApprox(kStart, 1e-15));
  EXPECT_TRUE(trajectory.position(1.0).isApprox(kGoal, 1e-15));
  expectEndConditions(trajectory);
  for (int k = 0; k < guess.times.size(); ++k) {
    const double tau = guess.times[k];
    const double s = 10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5);
    const Eigen::Vector3d onLine = kStart + s * (kGoal - kStart);
    EXPECT_LT((trajectory.position(tau) - onLine).norm(), 1e-12) << "tau " << tau;
  }
  // Monotone from start to goal per joint, never outside [start, goal].
  Eigen::Vector3d previous = kStart;
  for (int k = 1; k <= 2000; ++k) {
    const Eigen::Vector3d q = trajectory.position(k / 2000.0);
    for (int i = 0; i < 3; ++i) {
      const double direction = kGoal[i] >= kStart[i] ? 1.0 : -1.0;
      EXPECT_GE(direction * (q[i] - previous[i]), -1e-12) << "joint " << i << " tau " << k / 2000.0;
      EXPECT_LE(q[i], std::max(kStart[i], kGoal[i]) + 1e-12);
      EXPECT_GE(q[i], std::min(kStart[i], kGoal[i]) - 1e-12);
    }
    previous = q;
  }
}

TEST(SplineInitialGuess, PassesThroughUserSupportPointsExactly) {
  Eigen::MatrixXd supports(3, 2);
  supports << -1.2, 0.3,  //
      0.4, 0.9,           //
      0.2, 0.1;
  const Eigen::Vector2d times(0.3, 0.65);
  const InitialGuess guess = interpolateInitialGuess(kStart, kGoal, supports, times);
  const JointTrajectory trajectory(BSplineBasis(4, 20), guess.controlPoints, 2.5);
  EXPECT_LT((trajectory.position(0.3 * 2.5) - supports.col(0)).norm(), 1e-12);
  EXPECT_LT((trajectory.position(0.65 * 2.5) - supports.col(1)).norm(), 1e-12);
  EXPECT_TRUE(trajectory.position(0.0).isApprox(kStart, 1e-15));
  EXPECT_TRUE(trajectory.position(2.5).isApprox(kGoal, 1e-15));
  expectEndConditions(trajectory);
  // Every site (given and added) is interpolated; the added ones lie on the polyline.
  for (int k = 0; k < guess.times.size(); ++k) {
    EXPECT_LT((trajectory.position(guess.times[k] * 2.5) - guess.points.col(k)).norm(), 1e-12);
  }
  for (int k = 0; k + 1 < guess.times.size(); ++k) EXPECT_LT(guess.times[k], guess.times[k + 1]);
  for (int k = 0; k < guess.times.size(); ++k) {
    const double tau = guess.times[k];
    if (tau < 0.3) {
      const Eigen::Vector3d expected = kStart + tau / 0.3 * (supports.col(0) - kStart);
      EXPECT_LT((guess.points.col(k) - expected).norm(), 1e-14);
    }
  }
}

TEST(SplineInitialGuess, OtherDegreesAndUserKnots) {
  const std::vector<BSplineBasis> bases = {
      BSplineBasis(2, 9),
      BSplineBasis(3, 12),
      BSplineBasis(5, 20),
      BSplineBasis(7, 16),
      BSplineBasis(4, test::clampedKnots(4, {0.05, 0.3, 0.31, 0.6, 0.6, 0.9})),
      BSplineBasis(4, 6)};
  for (const BSplineBasis& basis : bases) {
    const Eigen::MatrixXd supports = Eigen::Vector3d(0.1, -0.5, 0.7);
    const Eigen::VectorXd times = Eigen::VectorXd::Constant(1, 0.45);
    const bool roomForSupport = basis.numControlPoints() > 6;
    const InitialGuess guess =
        roomForSupport ? interpolateInitialGuess(basis, kStart, kGoal, supports, times)
                       : interpolateInitialGuess(basis, kStart, kGoal, Eigen::MatrixXd(3, 0),
                                                 Eigen::VectorXd());
    const JointTrajectory trajectory(basis, guess.controlPoints, 1.0);
    expectEndConditions(trajectory);
    EXPECT_TRUE(trajectory.position(1.0).isApprox(kGoal, 1e-14));
    if (roomForSupport) {
      EXPECT_LT((trajectory.position(0.45) - supports).norm(), 1e-11);
    }
  }
}

TEST(SplineInitialGuess, SatisfiesBoundaryMapExactly) {
  const InitialGuess guess =
      interpolateInitialGuess(kStart, kGoal, Eigen::MatrixXd(3, 0), Eigen::VectorXd());
  for (bool zeroAcceleration : {false, true}) {
    const BoundaryMap map(20, kStart, kGoal, zeroAcceleration);
    EXPECT_EQ(map.expand(map.restrict(guess.controlPoints)), guess.controlPoints);
  }
}

TEST(SplineInitialGuess, RejectsImpossibleRequests) {
  const Eigen::MatrixXd none(3, 0);
  const Eigen::VectorXd noTimes;
  // n too small for the six end conditions, or for the support points.
  EXPECT_THROW(interpolateInitialGuess(kStart, kGoal, none, noTimes, 4, 5), InputError);
  EXPECT_THROW(interpolateInitialGuess(kStart, kGoal, Eigen::MatrixXd::Zero(3, 3),
                                       Eigen::Vector3d(0.2, 0.5, 0.7), 4, 8),
               InputError);
  EXPECT_THROW(interpolateInitialGuess(kStart, kGoal, none, noTimes, 1, 10), InputError);
  // Times outside (0, 1) or not increasing.
  EXPECT_THROW(interpolateInitialGuess(kStart, kGoal, Eigen::MatrixXd::Zero(3, 1),
                                       Eigen::VectorXd::Constant(1, 1.0)),
               InputError);
  EXPECT_THROW(interpolateInitialGuess(kStart, kGoal, Eigen::MatrixXd::Zero(3, 1),
                                       Eigen::VectorXd::Constant(1, 0.0)),
               InputError);
  EXPECT_THROW(interpolateInitialGuess(kStart, kGoal, Eigen::MatrixXd::Zero(3, 2),
                                       Eigen::Vector2d(0.6, 0.4)),
               InputError);
  EXPECT_THROW(interpolateInitialGuess(kStart, kGoal, Eigen::MatrixXd::Zero(3, 2),
                                       Eigen::Vector2d(0.4, 0.4)),
               InputError);
  // Size mismatches.
  EXPECT_THROW(interpolateInitialGuess(kStart, kGoal, Eigen::MatrixXd::Zero(2, 1),
                                       Eigen::VectorXd::Constant(1, 0.5)),
               InputError);
  EXPECT_THROW(interpolateInitialGuess(kStart, Eigen::Vector2d(0, 0), none, noTimes), InputError);
  // Sites crowded at the start cannot all be matched by distinct control points
  // (Schoenberg–Whitney): the message says which.
  Eigen::VectorXd crowded(8);
  for (int i = 0; i < 8; ++i) crowded[i] = 0.01 * (i + 1);
  try {
    interpolateInitialGuess(kStart, kGoal, Eigen::MatrixXd::Zero(3, 8), crowded);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("Schoenberg-Whitney"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace pemo::spline
