// The preconditioner's regularized sign-constrained least squares: the unique minimizer of
// |A y - b|² + μ² |y|² (unit columns, y >= 0 on signed ones), where the plain fit has many.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "nnls/nnls.hpp"
#include "nnls/regularized_nnls.hpp"
#include "nnls_reference.hpp"

namespace pemo::solvers::test {
namespace {

using detail::regularizedSignConstrainedLeastSquares;
using detail::signConstrainedLeastSquares;

// The same fit as a plain one of full column rank, [S; μ I] y = [b; 0] with S the unit columns
// of A, solved by the refactorizing reference; its coefficients are those of S.
Eigen::VectorXd augmentedReference(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                   const std::vector<char>& free, double mu) {
  const Eigen::VectorXd norms = A.colwise().norm().transpose();
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(A.rows() + A.cols(), A.cols());
  for (Eigen::Index c = 0; c < A.cols(); ++c) augmented.col(c).head(A.rows()) = A.col(c) / norms[c];
  augmented.bottomRows(A.cols()).diagonal().setConstant(mu);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(augmented.rows());
  rhs.head(b.size()) = b;
  return referenceSignConstrainedLeastSquares(augmented, rhs, free).cwiseQuotient(norms);
}

TEST(RegularizedSignConstrainedLeastSquares, MatchesTheAugmentedFitOnRandomProblems) {
  struct Case {
    int n, rows, support, bounds, freeRows;
  };
  // More signed columns than variables (many exact fits), free rows among them.
  const Case cases[] = {{30, 80, 6, 10, 0}, {40, 90, 8, 12, 5}, {60, 150, 12, 20, 3}};
  unsigned seed = 300;
  for (const double mu : {1e-1, 1e-2, 1e-3})
    for (const Case& c : cases) {
      const CertificateShape s =
          certificateShape(c.n, c.rows, c.support, c.bounds, c.freeRows, ++seed);
      const Eigen::VectorXd y = regularizedSignConstrainedLeastSquares(s.A, s.b, s.free, mu);
      const Eigen::VectorXd reference = augmentedReference(s.A, s.b, s.free, mu);
      for (Eigen::Index j = 0; j < y.size(); ++j) {
        if (!s.free[static_cast<std::size_t>(j)]) {
          EXPECT_GE(y[j], 0.0);
        }
      }
      EXPECT_LT((y - reference).lpNorm<Eigen::Infinity>(),
                1e-8 * std::max(1.0, reference.lpNorm<Eigen::Infinity>()))
          << "mu " << mu << ", seed " << seed;
    }
}

TEST(RegularizedSignConstrainedLeastSquares, OfManyExactFitsTakesTheUniqueShortOne) {
  // Columns e0, e0 (the same row twice, as coinciding samples give), 2 e1 and e0 + e1, signed,
  // b = (1, 1): every y >= 0 with y0 + y1 + y3 = 1, 2 y2 + y3 = 1 fits exactly. The regularized
  // fit is one of them to O(μ²), symmetric in the two copies of e0 whatever their order.
  Eigen::MatrixXd A(2, 4);
  A << 1, 1, 0, 1, 0, 0, 2, 1;
  const Eigen::VectorXd b = Eigen::Vector2d(1, 1);
  const std::vector<char> signedColumns(4, 0);
  const double mu = 1e-2;
  const Eigen::VectorXd y = regularizedSignConstrainedLeastSquares(A, b, signedColumns, mu);
  EXPECT_NEAR(y[0], y[1], 1e-14);
  const Eigen::VectorXd reference = augmentedReference(A, b, signedColumns, mu);
  EXPECT_LT((y - reference).lpNorm<Eigen::Infinity>(), 1e-12);
  // As μ → 0, the shortest exact fit in the unit columns' coefficients u = Sᵀw (S = A with unit
  // columns, S S ᵀw = b): w = (2/7, 4/7), u = (2/7, 2/7, 4/7, 3√2/7), y = u / |a| =
  // (2, 2, 2, 3) / 7; μ² = 1e-4 moves it by about that much.
  const Eigen::Vector4d shortest = Eigen::Vector4d(2, 2, 2, 3) / 7.0;
  EXPECT_LT((y - shortest).lpNorm<Eigen::Infinity>(), 1e-3) << y.transpose();
  Eigen::MatrixXd swapped = A;
  swapped.col(0).swap(swapped.col(1));
  const Eigen::VectorXd ySwapped =
      regularizedSignConstrainedLeastSquares(swapped, b, signedColumns, mu);
  EXPECT_LT((ySwapped - (Eigen::Vector4d() << y[1], y[0], y[2], y[3]).finished())
                .lpNorm<Eigen::Infinity>(),
            1e-14);
  // The plain fit takes one exact fit of many, here the single column most correlated with b
  // (b = √2 · its unit column): the rule this replaces.
  const Eigen::VectorXd plain = signConstrainedLeastSquares(A, b, signedColumns);
  EXPECT_LT((A * plain - b).norm(), 1e-14);
  EXPECT_GT((plain - y).lpNorm<Eigen::Infinity>(), 0.1) << plain.transpose();
}

TEST(RegularizedSignConstrainedLeastSquares, ARoundoffChangeOfBMovesTheFitByRoundoff) {
  const CertificateShape s = certificateShape(40, 120, 8, 12, 0, 77);
  const double mu = 1e-2;
  const Eigen::VectorXd y = regularizedSignConstrainedLeastSquares(s.A, s.b, s.free, mu);
  Eigen::VectorXd moved = s.b;
  moved[3] += 1e-15 * s.b.norm();
  const Eigen::VectorXd yMoved = regularizedSignConstrainedLeastSquares(s.A, moved, s.free, mu);
  EXPECT_LT((yMoved - y).lpNorm<Eigen::Infinity>(), 1e-10 * y.lpNorm<Eigen::Infinity>());
}

TEST(RegularizedSignConstrainedLeastSquares, WrongSignAndZeroColumnsStayAtZero) {
  Eigen::MatrixXd A(3, 3);
  A << 1, 0, 0, 0, 1, 0, 0, 0, 0;
  const Eigen::VectorXd b = (Eigen::VectorXd(3) << -1.0, 2.0, 0.5).finished();
  const Eigen::VectorXd y = regularizedSignConstrainedLeastSquares(A, b, {0, 0, 0}, 1e-2);
  EXPECT_EQ(y[0], 0.0);
  EXPECT_NEAR(y[1], 2.0 / (1.0 + 1e-4), 1e-14);
  EXPECT_EQ(y[2], 0.0);
  const Eigen::VectorXd freeY = regularizedSignConstrainedLeastSquares(A, b, {1, 0, 0}, 1e-2);
  EXPECT_NEAR(freeY[0], -1.0 / (1.0 + 1e-4), 1e-14);
}

}  // namespace
}  // namespace pemo::solvers::test
