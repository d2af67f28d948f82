#include <gtest/gtest.h>

#include <cmath>

#include "pemo/core/error.hpp"
#include "pemo/spline/joint_trajectory.hpp"
#include "spline_test_support.hpp"

namespace pemo::spline {
namespace {

constexpr double kFinalTime = 1.7;

JointTrajectory makeTrajectory(const BSplineBasis& basis, unsigned seed = 3) {
  return JointTrajectory(basis, test::randomMatrix(3, basis.numControlPoints(), seed), kFinalTime);
}

TEST(SplineTrajectory, TimeDerivativesMatchCentralDifferences) {
  constexpr double h = 1e-6;  // in τ; in t it is h · t_f
  for (const BSplineBasis& basis : test::testBases()) {
    const JointTrajectory trajectory = makeTrajectory(basis);
    Eigen::VectorXd plus(3), minus(3), exact(3);
    for (double tau : test::pointsAwayFromKnots(basis, 20, 4 * h)) {
      const double t = tau * kFinalTime;
      const double dt = h * kFinalTime;
      for (int order = 1; order <= 3; ++order) {
        trajectory.derivative(t + dt, order - 1, plus);
        trajectory.derivative(t - dt, order - 1, minus);
        trajectory.derivative(t, order, exact);
        const Eigen::VectorXd fd = (plus - minus) / (2 * dt);
        for (int i = 0; i < 3; ++i) {
          EXPECT_NEAR(exact[i], fd[i], 1e-6 * (1.0 + std::abs(exact[i]) + std::abs(plus[i])))
              << "degree " << basis.degree() << " order " << order << " t " << t;
        }
      }
    }
  }
}

TEST(SplineTrajectory, EvaluateAgreesWithDerivativeAndScaling) {
  const BSplineBasis basis(4, 20);
  const JointTrajectory trajectory = makeTrajectory(basis);
  Eigen::VectorXd q(3), qd(3), qdd(3), reference(3);
  BasisDerivatives ders;
  for (double t : {0.0, 0.3, 0.85, 1.2, kFinalTime}) {
    trajectory.evaluate(t, q, qd, qdd);
    EXPECT_TRUE(q.isApprox(trajectory.position(t), 1e-15));
    EXPECT_TRUE(qd.isApprox(trajectory.velocity(t), 1e-15));
    EXPECT_TRUE(qdd.isApprox(trajectory.acceleration(t), 1e-15));
    // q̈ = (1/t_f²) Σ d N'' written out from the basis.
    const int span = basis.evaluate(t / kFinalTime, 2, ders);
    reference.setZero();
    for (int r = 0; r <= 4; ++r)
      reference += ders(2, r) * trajectory.controlPoints().col(span - 4 + r);
    EXPECT_TRUE(qdd.isApprox(reference / (kFinalTime * kFinalTime), 1e-13));
  }
  EXPECT_TRUE(trajectory.position(0.0).isApprox(trajectory.controlPoints().col(0), 1e-15));
  EXPECT_TRUE(trajectory.position(kFinalTime).isApprox(trajectory.controlPoints().col(19), 1e-15));
}

TEST(SplineTrajectory, GridEvaluationEqualsPointwise) {
  for (const BSplineBasis& basis : test::testBases()) {
    const JointTrajectory trajectory = makeTrajectory(basis);
    const Eigen::VectorXd taus = Eigen::VectorXd::LinSpaced(57, 0.0, 1.0);
    const SampledBasis sampled = sampleBasis(basis, taus, 3);
    Eigen::MatrixXd Q(3, 57), Qd(3, 57), Qdd(3, 57), jerk(3, 57);
    trajectory.evaluate(sampled, Q, Qd, Qdd);
    trajectory.derivative(sampled, 3, jerk);
    // Writing into a block of a larger matrix (outer stride ≠ rows) gives the same numbers.
    Eigen::MatrixXd stacked = Eigen::MatrixXd::Constant(9, 57, 7.0);
    trajectory.derivative(sampled, 1, stacked.middleRows(3, 3));
    EXPECT_EQ(stacked.middleRows(3, 3), Qd);
    EXPECT_TRUE((stacked.topRows(3).array() == 7.0).all());
    Eigen::VectorXd point(3);
    for (int k = 0; k < 57; ++k) {
      const Eigen::MatrixXd* grids[] = {&Q, &Qd, &Qdd, &jerk};
      for (int order = 0; order <= 3; ++order) {
        trajectory.derivativeAtTau(taus[k], order, point);
        EXPECT_TRUE(grids[order]->col(k).isApprox(point, 1e-13) ||
                    (grids[order]->col(k) - point).norm() < 1e-12)
            << "order " << order << " tau " << taus[k];
      }
    }
  }
}

TEST(SplineTrajectory, ControlPointSensitivityMatchesFiniteDifferences) {
  const BSplineBasis basis(4, test::clampedKnots(4, {0.05, 0.3, 0.31, 0.6, 0.6, 0.9}));
  JointTrajectory trajectory = makeTrajectory(basis);
  const Eigen::MatrixXd D = trajectory.controlPoints();
  constexpr double h = 1e-6;
  Eigen::VectorXd plus(3), minus(3);
  for (double t : {0.0, 0.2, 0.52, 1.02, kFinalTime}) {
    for (int order = 0; order <= 3; ++order) {
      const BasisRow row = trajectory.controlPointSensitivity(t, order);
      ASSERT_EQ(row.size, 5);
      for (int j = 0; j < basis.numControlPoints(); ++j) {
        const int joint = j % 3;
        Eigen::MatrixXd shifted = D;
        shifted(joint, j) += h;
        trajectory.setControlPoints(shifted);
        trajectory.derivative(t, order, plus);
        shifted(joint, j) -= 2 * h;
        trajectory.setControlPoints(shifted);
        trajectory.derivative(t, order, minus);
        trajectory.setControlPoints(D);
        const double fd = (plus[joint] - minus[joint]) / (2 * h);
        const bool inRow = j >= row.first && j < row.first + row.size;
        const double exact = inRow ? row.value[j - row.first] : 0.0;
        EXPECT_NEAR(exact, fd, 1e-7 * (1.0 + std::abs(exact)))
            << "t " << t << " order " << order << " j " << j;
        // Other joints do not depend on this joint's control points.
        EXPECT_EQ(plus[(joint + 1) % 3], minus[(joint + 1) % 3]);
      }
    }
  }
}

TEST(SplineTrajectory, FinalTimeSensitivityAtFixedTauMatchesFiniteDifferences) {
  const BSplineBasis basis(4, 20);
  JointTrajectory trajectory = makeTrajectory(basis);
  const Eigen::VectorXd taus = Eigen::VectorXd::LinSpaced(23, 0.0, 1.0);
  const SampledBasis sampled = sampleBasis(basis, taus, 3);
  constexpr double h = 1e-6;
  for (int order = 0; order <= 3; ++order) {
    Eigen::MatrixXd exact(3, 23), plus(3, 23), minus(3, 23);
    trajectory.finalTimeSensitivity(sampled, order, exact);
    trajectory.setFinalTime(kFinalTime + h);
    trajectory.derivative(sampled, order, plus);
    trajectory.setFinalTime(kFinalTime - h);
    trajectory.derivative(sampled, order, minus);
    trajectory.setFinalTime(kFinalTime);
    const Eigen::MatrixXd fd = (plus - minus) / (2 * h);
    EXPECT_LT((exact - fd).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + exact.cwiseAbs().maxCoeff()))
        << "order " << order;
    Eigen::VectorXd pointwise(3);
    trajectory.finalTimeSensitivity(taus[7], order, pointwise);
    EXPECT_TRUE(pointwise.isApprox(exact.col(7), 1e-13) || pointwise.norm() < 1e-14);
  }
}

TEST(SplineTrajectory, RejectsBadInput) {
  const BSplineBasis basis(4, 20);
  const Eigen::MatrixXd D = test::randomMatrix(2, 20, 1);
  EXPECT_THROW(JointTrajectory(basis, test::randomMatrix(2, 19, 1), 1.0), InputError);
  EXPECT_THROW(JointTrajectory(basis, D, 0.0), InputError);
  EXPECT_THROW(JointTrajectory(basis, D, -1.0), InputError);
  EXPECT_THROW(JointTrajectory(basis, D, std::nan("")), InputError);
  EXPECT_THROW(JointTrajectory(BSplineBasis(0, 5), test::randomMatrix(2, 5, 1), 1.0), InputError);
  JointTrajectory trajectory(basis, D, 1.0);
  EXPECT_THROW(trajectory.setControlPoints(test::randomMatrix(3, 20, 1)), InputError);
  Eigen::VectorXd wrong(3), right(2);
  EXPECT_THROW(trajectory.derivative(0.5, 1, wrong), InputError);
  EXPECT_THROW(trajectory.derivative(0.5, 4, right), InputError);
  EXPECT_THROW(trajectory.derivative(1.5, 0, right), InputError);  // t > t_f
  const SampledBasis onlyValues = sampleBasis(basis, Eigen::VectorXd::LinSpaced(4, 0, 1), 0);
  Eigen::MatrixXd out(2, 4);
  EXPECT_THROW(trajectory.derivative(onlyValues, 1, out), InputError);
  const SampledBasis otherBasis =
      sampleBasis(BSplineBasis(3, 20), Eigen::VectorXd::LinSpaced(4, 0, 1));
  EXPECT_THROW(trajectory.derivative(otherBasis, 0, out), InputError);
}

}  // namespace
}  // namespace pemo::spline
