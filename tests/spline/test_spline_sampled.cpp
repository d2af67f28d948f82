#include <gtest/gtest.h>

#include <cmath>

#include "pemo/core/error.hpp"
#include "pemo/spline/sampled_basis.hpp"
#include "spline_test_support.hpp"

namespace pemo::spline {
namespace {

Eigen::VectorXd gridWithKnots(const BSplineBasis& basis, int count) {
  // A uniform grid plus every knot, so rows at breaks are exercised too.
  Eigen::VectorXd taus(count + basis.knots().size());
  taus.head(count) = Eigen::VectorXd::LinSpaced(count, 0.0, 1.0);
  taus.tail(basis.knots().size()) = basis.knots();
  return taus;
}

TEST(SplineSampled, ValuesMatchDeBoor) {
  for (const BSplineBasis& basis : test::testBases()) {
    const Eigen::VectorXd taus = gridWithKnots(basis, 101);
    const SampledBasis sampled = sampleBasis(basis, taus, 0);
    const Eigen::MatrixXd D = test::randomMatrix(3, basis.numControlPoints(), 11);
    const Eigen::MatrixXd Q = D * Eigen::MatrixXd(sampled.N[0]).transpose();
    for (int k = 0; k < taus.size(); ++k) {
      for (int i = 0; i < 3; ++i) {
        const double reference =
            test::deBoor(basis.degree(), basis.knots(), D.row(i).transpose(), taus[k]);
        EXPECT_NEAR(Q(i, k), reference, 1e-13 * (1.0 + std::abs(reference)))
            << "degree " << basis.degree() << " tau " << taus[k];
      }
    }
  }
}

TEST(SplineSampled, DerivativesMatchDeBoorOfDifferencedCoefficients) {
  // d/dτ of Σ d_j N_{j,p} is Σ c_j N_{j,p-1} on the inner knots with
  // c_j = p (d_{j+1} − d_j) / (u_{j+p+1} − u_{j+1}); evaluated here by de Boor.
  for (const BSplineBasis& basis : test::testBases()) {
    if (basis.maxInteriorMultiplicity() > basis.degree() - 2) continue;
    const Eigen::VectorXd taus = Eigen::VectorXd::LinSpaced(73, 0.0, 1.0);
    const SampledBasis sampled = sampleBasis(basis, taus, 2);
    const Eigen::VectorXd d0 = test::randomMatrix(1, basis.numControlPoints(), 5).transpose();
    Eigen::VectorXd d = d0;
    Eigen::VectorXd knots = basis.knots();
    int p = basis.degree();
    for (int order = 1; order <= 2; ++order) {
      Eigen::VectorXd c(d.size() - 1);
      for (int j = 0; j < c.size(); ++j)
        c[j] = p * (d[j + 1] - d[j]) / (knots[j + p + 1] - knots[j + 1]);
      d = c;
      knots = Eigen::VectorXd(knots.segment(1, knots.size() - 2));
      --p;
      const Eigen::VectorXd values = sampled.N[order] * d0;
      for (int k = 0; k < taus.size(); ++k) {
        const double reference = test::deBoor(p, knots, d, taus[k]);
        EXPECT_NEAR(values[k], reference, 1e-10 * (1.0 + std::abs(reference)))
            << "degree " << basis.degree() << " order " << order << " tau " << taus[k];
      }
    }
  }
}

TEST(SplineSampled, FixedStructureOfPPlusOnePerRow) {
  const BSplineBasis basis(4, 20);
  const Eigen::VectorXd taus = gridWithKnots(basis, 100);
  const SampledBasis sampled = sampleBasis(basis, taus, 3);
  ASSERT_EQ(sampled.maxOrder(), 3);
  ASSERT_EQ(sampled.numSamples(), taus.size());
  for (const SampledBasis::Matrix& matrix : sampled.N) {
    EXPECT_TRUE(matrix.isCompressed());
    EXPECT_EQ(matrix.rows(), taus.size());
    EXPECT_EQ(matrix.cols(), 20);
    EXPECT_EQ(matrix.nonZeros(), 5 * taus.size());
    for (int k = 0; k < matrix.outerSize(); ++k) {
      int expected = sampled.first[k];
      for (SampledBasis::Matrix::InnerIterator it(matrix, k); it; ++it)
        EXPECT_EQ(it.col(), expected++);
      EXPECT_EQ(expected, sampled.first[k] + 5);
    }
  }
}

TEST(SplineSampled, RejectsBadInput) {
  const BSplineBasis basis(4, 20);
  EXPECT_THROW(sampleBasis(basis, Eigen::VectorXd::Constant(3, 1.5)), InputError);
  EXPECT_THROW(sampleBasis(basis, Eigen::VectorXd::LinSpaced(3, 0, 1), 4), InputError);
  EXPECT_THROW(sampleBasis(basis, Eigen::VectorXd::LinSpaced(3, 0, 1), -1), InputError);
}

}  // namespace
}  // namespace pemo::spline
