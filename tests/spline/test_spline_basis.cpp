#include <gtest/gtest.h>

#include <cmath>

#include "pemo/core/error.hpp"
#include "pemo/spline/bspline_basis.hpp"
#include "spline_test_support.hpp"

namespace pemo::spline {
namespace {

using test::clampedKnots;
using test::testBases;

TEST(SplineBasis, UniformClampedKnots) {
  const BSplineBasis basis(4, 20);
  ASSERT_EQ(basis.knots().size(), 25);
  for (int i = 0; i <= 4; ++i) {
    EXPECT_EQ(basis.knots()[i], 0.0);
    EXPECT_EQ(basis.knots()[24 - i], 1.0);
  }
  for (int i = 5; i < 20; ++i) EXPECT_DOUBLE_EQ(basis.knots()[i], (i - 4) / 16.0);
  EXPECT_EQ(basis.degree(), 4);
  EXPECT_EQ(basis.numControlPoints(), 20);
  EXPECT_EQ(basis.maxInteriorMultiplicity(), 1);
}

TEST(SplineBasis, FindSpanBracketsParameter) {
  for (const BSplineBasis& basis : testBases()) {
    const Eigen::VectorXd& u = basis.knots();
    const int n = basis.numControlPoints();
    for (int k = 0; k <= 200; ++k) {
      const double tau = k / 200.0;
      const int span = basis.findSpan(tau);
      ASSERT_GE(span, basis.degree());
      ASSERT_LE(span, n - 1);
      EXPECT_LE(u[span], tau);
      if (tau < 1.0) {
        EXPECT_LT(tau, u[span + 1]);
      }
    }
    EXPECT_EQ(basis.findSpan(1.0), n - 1);
    EXPECT_LT(u[n - 1], u[n]);  // last span is not empty
  }
}

TEST(SplineBasis, PartitionOfUnityAndNonNegativity) {
  for (const BSplineBasis& basis : testBases()) {
    BasisValues values;
    BasisDerivatives ders;
    for (int k = 0; k <= 500; ++k) {
      const double tau = k / 500.0;
      const int span = basis.findSpan(tau);
      basis.basisFunctions(span, tau, values);
      basis.basisDerivatives(span, tau, 3, ders);
      double sum = 0.0;
      for (int r = 0; r <= basis.degree(); ++r) {
        EXPECT_GE(values[r], -1e-15);
        EXPECT_NEAR(values[r], ders(0, r), 1e-15);
        sum += values[r];
      }
      EXPECT_NEAR(sum, 1.0, 1e-14) << "degree " << basis.degree() << " tau " << tau;
      // The derivatives of a constant vanish: every derivative row sums to 0.
      for (int order = 1; order <= 3; ++order) {
        double scale = 0.0;
        double derivativeSum = 0.0;
        for (int r = 0; r <= basis.degree(); ++r) {
          derivativeSum += ders(order, r);
          scale += std::abs(ders(order, r));
        }
        EXPECT_NEAR(derivativeSum, 0.0, 1e-12 * (1.0 + scale));
      }
    }
  }
}

TEST(SplineBasis, EndpointInterpolation) {
  for (const BSplineBasis& basis : testBases()) {
    const int p = basis.degree();
    BasisDerivatives ders;
    // At τ = 0 only N_0 is nonzero; at τ = 1 only N_{n-1}.
    EXPECT_EQ(basis.evaluate(0.0, 0, ders), p);
    EXPECT_NEAR(ders(0, 0), 1.0, 1e-15);
    for (int r = 1; r <= p; ++r) EXPECT_NEAR(ders(0, r), 0.0, 1e-15);
    EXPECT_EQ(basis.evaluate(1.0, 0, ders), basis.numControlPoints() - 1);
    EXPECT_NEAR(ders(0, p), 1.0, 1e-15);
    for (int r = 0; r < p; ++r) EXPECT_NEAR(ders(0, r), 0.0, 1e-15);
  }
}

TEST(SplineBasis, DerivativesMatchCentralDifferences) {
  constexpr double h = 1e-6;
  for (const BSplineBasis& basis : testBases()) {
    const int p = basis.degree();
    for (double tau : test::pointsAwayFromKnots(basis, 40, 4 * h)) {
      BasisDerivatives ders;
      BasisDerivatives plus;
      BasisDerivatives minus;
      // Same span on both sides because the points keep clear of knots.
      const int span = basis.findSpan(tau);
      basis.basisDerivatives(span, tau, 3, ders);
      basis.basisDerivatives(span, tau + h, 3, plus);
      basis.basisDerivatives(span, tau - h, 3, minus);
      ASSERT_EQ(basis.findSpan(tau + h), span);
      ASSERT_EQ(basis.findSpan(tau - h), span);
      for (int order = 1; order <= 3; ++order) {
        for (int r = 0; r <= p; ++r) {
          const double fd = (plus(order - 1, r) - minus(order - 1, r)) / (2 * h);
          const double exact = order <= p ? ders(order, r) : 0.0;
          // Truncation h²/6 |f'''| plus rounding ε |f| / h, both bounded by the row scale.
          const double scale = 1.0 + std::abs(ders(order - 1, r)) + std::abs(exact);
          EXPECT_NEAR(ders(order, r), fd, 1e-6 * scale)
              << "degree " << p << " order " << order << " r " << r << " tau " << tau;
        }
      }
    }
  }
}

TEST(SplineBasis, OrdersAboveDegreeAreZero) {
  const BSplineBasis basis(1, 5);
  BasisDerivatives ders;
  ders.setConstant(42.0);
  basis.evaluate(0.37, 3, ders);
  for (int r = 0; r <= 1; ++r) {
    EXPECT_EQ(ders(2, r), 0.0);
    EXPECT_EQ(ders(3, r), 0.0);
  }
}

TEST(SplineBasis, ParameterRoundingIsClampedButFarValuesThrow) {
  const BSplineBasis basis(4, 20);
  BasisDerivatives ders;
  EXPECT_EQ(basis.findSpan(1.0 + 1e-14), 19);
  EXPECT_EQ(basis.findSpan(-1e-14), 4);
  EXPECT_THROW(basis.findSpan(1.001), InputError);
  EXPECT_THROW(basis.findSpan(-0.1), InputError);
  EXPECT_THROW(basis.findSpan(std::nan("")), InputError);
  EXPECT_THROW(basis.evaluate(0.5, 4, ders), InputError);
}

TEST(SplineBasis, RejectsInvalidConstruction) {
  EXPECT_THROW(BSplineBasis(4, 4), InputError);  // fewer than p + 1 control points
  EXPECT_THROW(BSplineBasis(-1, 5), InputError);
  EXPECT_THROW(BSplineBasis(kMaxDegree + 1, 20), InputError);
  // Decreasing interior knots.
  EXPECT_THROW(BSplineBasis(2, clampedKnots(2, {0.5, 0.4})), InputError);
  // Not clamped: ends repeated only p times.
  Eigen::VectorXd unclamped(7);
  unclamped << 0, 0, 0.3, 0.6, 1, 1, 1;
  EXPECT_THROW(BSplineBasis(2, unclamped), InputError);
  // Not on [0, 1].
  Eigen::VectorXd shifted = clampedKnots(2, {0.5});
  shifted.tail(3).setConstant(2.0);
  EXPECT_THROW(BSplineBasis(2, shifted), InputError);
  // Interior knot repeated p + 2 times, and an end repeated p + 2 times.
  EXPECT_THROW(BSplineBasis(2, clampedKnots(2, {0.5, 0.5, 0.5, 0.5})), InputError);
  EXPECT_THROW(BSplineBasis(2, clampedKnots(2, {0.0})), InputError);
  Eigen::VectorXd notFinite = clampedKnots(2, {0.5});
  notFinite[3] = std::nan("");
  EXPECT_THROW(BSplineBasis(2, notFinite), InputError);
  // p + 1 interior repeats are a valid (discontinuous) basis.
  EXPECT_EQ(BSplineBasis(2, clampedKnots(2, {0.5, 0.5, 0.5})).maxInteriorMultiplicity(), 3);
}

TEST(SplineBasis, ErrorMessageNamesTheOffendingKnot) {
  try {
    BSplineBasis(2, clampedKnots(2, {0.5, 0.4}));
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("knot 4"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace pemo::spline
