#include <gtest/gtest.h>

#include <cmath>

#include "pemo/core/error.hpp"
#include "pemo/spline/hodograph.hpp"
#include "pemo/spline/joint_trajectory.hpp"
#include "spline_test_support.hpp"

namespace pemo::spline {
namespace {

TEST(SplineHodograph, ShapesAndBases) {
  const BSplineBasis basis(4, 20);
  const Hodograph first = derivativeControlPoints(basis, 1);
  const Hodograph second = derivativeControlPoints(basis, 2);
  EXPECT_EQ(first.map.rows(), 19);
  EXPECT_EQ(first.map.cols(), 20);
  EXPECT_EQ(first.basis.degree(), 3);
  EXPECT_EQ(first.basis.numControlPoints(), 19);
  EXPECT_EQ(first.map.nonZeros(), 2 * 19);
  EXPECT_EQ(second.map.rows(), 18);
  EXPECT_EQ(second.basis.degree(), 2);
  EXPECT_EQ(second.basis.numControlPoints(), 18);
  EXPECT_EQ(second.map.nonZeros(), 3 * 18);
  EXPECT_EQ(second.basis.knots(), basis.knots().segment(2, basis.knots().size() - 4));
  const Hodograph third = derivativeControlPoints(basis, 3);
  EXPECT_EQ(third.map.rows(), 17);
  EXPECT_EQ(third.basis.degree(), 1);
  EXPECT_EQ(third.map.nonZeros(), 4 * 17);
}

TEST(SplineHodograph, HodographCurveIsTheDerivative) {
  for (const BSplineBasis& basis : test::testBases()) {
    for (int order = 1; order <= 3; ++order) {
      if (order > basis.degree() || basis.maxInteriorMultiplicity() > basis.degree() - order + 1) {
        continue;
      }
      const Hodograph hodograph = derivativeControlPoints(basis, order);
      const Eigen::MatrixXd D = test::randomMatrix(2, basis.numControlPoints(), 21);
      const Eigen::MatrixXd C = D * Eigen::MatrixXd(hodograph.map).transpose();
      const JointTrajectory trajectory(basis, D, 1.0);
      const Eigen::VectorXd taus = Eigen::VectorXd::LinSpaced(97, 0.0, 1.0);
      const SampledBasis own = sampleBasis(hodograph.basis, taus, 0);
      const Eigen::MatrixXd fromHodograph = C * Eigen::MatrixXd(own.N[0]).transpose();
      Eigen::VectorXd direct(2);
      for (int k = 0; k < taus.size(); ++k) {
        trajectory.derivativeAtTau(taus[k], order, direct);
        EXPECT_LT((fromHodograph.col(k) - direct).norm(), 1e-11 * (1.0 + direct.norm()))
            << "degree " << basis.degree() << " order " << order << " tau " << taus[k];
      }
    }
  }
}

TEST(SplineHodograph, ControlPointBoundsEncloseDenselySampledDerivative) {
  for (const BSplineBasis& basis : test::testBases()) {
    for (int order = 1; order <= 3; ++order) {
      if (order > basis.degree() || basis.maxInteriorMultiplicity() > basis.degree() - order + 1) {
        continue;
      }
      const double finalTime = 0.8;
      const Hodograph hodograph = derivativeControlPoints(basis, order);
      const Eigen::MatrixXd D = test::randomMatrix(3, basis.numControlPoints(), 33);
      const JointTrajectory trajectory(basis, D, finalTime);
      // Bounds in time: hodograph control points / t_f^order.
      const Eigen::MatrixXd C =
          D * Eigen::MatrixXd(hodograph.map).transpose() / std::pow(finalTime, order);
      const Eigen::VectorXd lower = C.rowwise().minCoeff();
      const Eigen::VectorXd upper = C.rowwise().maxCoeff();
      const SampledBasis dense = sampleBasis(basis, Eigen::VectorXd::LinSpaced(5001, 0.0, 1.0), 3);
      Eigen::MatrixXd values(3, 5001);
      trajectory.derivative(dense, order, values);
      for (int i = 0; i < 3; ++i) {
        EXPECT_GE(values.row(i).minCoeff(), lower[i] - 1e-9 * (1 + std::abs(lower[i])));
        EXPECT_LE(values.row(i).maxCoeff(), upper[i] + 1e-9 * (1 + std::abs(upper[i])));
      }
    }
  }
}

TEST(SplineHodograph, RejectsImpossibleOrders) {
  EXPECT_THROW(derivativeControlPoints(BSplineBasis(4, 20), 4), InputError);
  EXPECT_THROW(derivativeControlPoints(BSplineBasis(2, 8), 3), InputError);
  EXPECT_THROW(derivativeControlPoints(BSplineBasis(4, 20), 0), InputError);
  EXPECT_THROW(derivativeControlPoints(BSplineBasis(1, 5), 2), InputError);
  // C0 at 0.6 (multiplicity p): q̇ exists as a spline, q̈ does not.
  const BSplineBasis kinked(2, test::clampedKnots(2, {0.2, 0.6, 0.6, 0.7}));
  EXPECT_NO_THROW(derivativeControlPoints(kinked, 1));
  EXPECT_THROW(derivativeControlPoints(kinked, 2), InputError);
  const BSplineBasis broken(2, test::clampedKnots(2, {0.5, 0.5, 0.5}));
  EXPECT_THROW(derivativeControlPoints(broken, 1), InputError);
}

}  // namespace
}  // namespace pemo::spline
