// The certificate's sign-constrained least squares with a column-updated QR, against the plain
// algorithm that refactorizes the passive matrix at every step (nnls_reference.cpp).
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <random>
#include <vector>

#include "nnls/column_qr.hpp"
#include "nnls/nnls.hpp"
#include "nnls_reference.hpp"

namespace pemo::solvers::test {
namespace {

using detail::ColumnQr;
using detail::signConstrainedLeastSquares;

Eigen::MatrixXd randomMatrix(int rows, int cols, std::mt19937& random) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = normal(random);
  return m;
}

double relativeGap(const Eigen::VectorXd& y, const Eigen::VectorXd& reference) {
  return (y - reference).lpNorm<Eigen::Infinity>() /
         std::max(1.0, reference.lpNorm<Eigen::Infinity>());
}

TEST(ColumnQr, AppendsAndDeletesColumnsKeepingTheLeastSquaresSolution) {
  std::mt19937 random(7);
  const int n = 12;
  const Eigen::MatrixXd pool = randomMatrix(n, 10, random);
  const Eigen::VectorXd b = randomMatrix(n, 1, random);
  ColumnQr qr;
  qr.reset(b);
  std::vector<int> held;
  // Append 0..7, delete the first, a middle and the last one, append two more.
  for (int c = 0; c < 8; ++c) {
    ASSERT_TRUE(qr.append(pool.col(c), 1e-12));
    held.push_back(c);
  }
  for (const int position : {0, 3, 5}) {
    qr.remove(position);
    held.erase(held.begin() + position);
  }
  for (const int c : {8, 9}) {
    ASSERT_TRUE(qr.append(pool.col(c), 1e-12));
    held.push_back(c);
  }
  ASSERT_EQ(qr.size(), static_cast<int>(held.size()));
  Eigen::MatrixXd Ap(n, static_cast<Eigen::Index>(held.size()));
  for (std::size_t i = 0; i < held.size(); ++i)
    Ap.col(static_cast<Eigen::Index>(i)) = pool.col(held[i]);
  Eigen::VectorXd y(qr.size());
  qr.solve(y);
  const Eigen::VectorXd reference = Ap.colPivHouseholderQr().solve(b);
  EXPECT_LT(relativeGap(y, reference), 1e-12) << y.transpose() << "\n" << reference.transpose();
}

TEST(ColumnQr, RefusesAColumnInTheSpanAndKeepsItsFactors) {
  std::mt19937 random(8);
  const Eigen::MatrixXd pool = randomMatrix(6, 3, random);
  const Eigen::VectorXd b = randomMatrix(6, 1, random);
  ColumnQr qr;
  qr.reset(b);
  ASSERT_TRUE(qr.append(pool.col(0), 1e-12));
  ASSERT_TRUE(qr.append(pool.col(1), 1e-12));
  Eigen::VectorXd before(2), after(2);
  qr.solve(before);
  EXPECT_FALSE(qr.append(0.3 * pool.col(0) - 2.0 * pool.col(1), 1e-12));
  EXPECT_EQ(qr.size(), 2);
  qr.solve(after);
  EXPECT_EQ(before, after);
  EXPECT_TRUE(qr.append(pool.col(2), 1e-12));
}

TEST(SignConstrainedLeastSquares, MatchesTheRefactorizingAlgorithmOnRandomProblems) {
  struct Case {
    int n, rows, support, bounds, freeRows;
  };
  // Independent columns (rows < n), more signed columns than variables, free rows among them,
  // and the certificate's size on the real robots (n ~ 140, several hundred active columns).
  const Case cases[] = {{30, 20, 6, 0, 0},
                        {30, 80, 6, 10, 0},
                        {40, 90, 8, 12, 5},
                        {40, 60, 30, 0, 60},
                        {140, 400, 29, 30, 4}};
  unsigned seed = 100;
  for (const Case& c : cases)
    for (int repeat = 0; repeat < 3; ++repeat) {
      const CertificateShape s =
          certificateShape(c.n, c.rows, c.support, c.bounds, c.freeRows, ++seed);
      const Eigen::VectorXd y = signConstrainedLeastSquares(s.A, s.b, s.free);
      const Eigen::VectorXd reference = referenceSignConstrainedLeastSquares(s.A, s.b, s.free);
      int active = 0;
      for (Eigen::Index j = 0; j < y.size(); ++j) {
        if (!s.free[static_cast<std::size_t>(j)]) {
          EXPECT_GE(y[j], 0.0);
        }
        active += y[j] != 0.0;
      }
      EXPECT_GT(active, 0);
      EXPECT_LT(relativeGap(y, reference), 1e-9) << "n " << c.n << ", seed " << seed;
      EXPECT_NEAR((s.A * y - s.b).norm(), (s.A * reference - s.b).norm(), 1e-10 * s.b.norm());
    }
}

TEST(SignConstrainedLeastSquares, DependentFreeColumnsGetTheMinimumNormSplit) {
  std::mt19937 random(9);
  const int n = 20;
  const Eigen::MatrixXd base = randomMatrix(n, 8, random);
  // Columns 0..7 free, 8 = 2·col 0 (free), 9 = col 1 - col 2 (free), 10..13 signed, 14 zero.
  Eigen::MatrixXd A(n, 15);
  A.leftCols(8) = base;
  A.col(8) = 2.0 * base.col(0);
  A.col(9) = base.col(1) - base.col(2);
  A.middleCols(10, 4) = randomMatrix(n, 4, random);
  A.col(14).setZero();
  std::vector<char> free(15, 0);
  for (int c = 0; c < 10; ++c) free[static_cast<std::size_t>(c)] = 1;
  for (int repeat = 0; repeat < 4; ++repeat) {
    const Eigen::VectorXd b = randomMatrix(n, 1, random);
    const Eigen::VectorXd y = signConstrainedLeastSquares(A, b, free);
    const Eigen::VectorXd reference = referenceSignConstrainedLeastSquares(A, b, free);
    EXPECT_LT(relativeGap(y, reference), 1e-9) << y.transpose() << "\n" << reference.transpose();
    EXPECT_EQ(y[14], 0.0);
    // Minimum norm of the coefficients of the unit columns, y_i |a_i|: orthogonal to the null
    // vectors v (A v = 0) scaled likewise, v_i |a_i|, so Σ y_i |a_i|² v_i = 0 for
    // v = 2 e0 - e8 and v = e1 - e2 - e9.
    const Eigen::VectorXd weighted = y.cwiseProduct(A.colwise().squaredNorm().transpose());
    EXPECT_NEAR(2.0 * weighted[0] - weighted[8], 0.0, 1e-9);
    EXPECT_NEAR(weighted[1] - weighted[2] - weighted[9], 0.0, 1e-9);
  }
  // Let free, all columns (more than the rows) reproduce the plain minimum-norm solution.
  const Eigen::VectorXd b = randomMatrix(n, 1, random);
  const std::vector<char> allFree(15, 1);
  EXPECT_LT(relativeGap(signConstrainedLeastSquares(A, b, allFree),
                        referenceSignConstrainedLeastSquares(A, b, allFree)),
            1e-9);
}

TEST(SignConstrainedLeastSquares, WrongSignColumnsStayAtZero) {
  // b = -a0 + a1: the best fit with y0 >= 0 leaves y0 at zero and fits a1 alone.
  Eigen::MatrixXd A(3, 2);
  A << 1, 0, 0, 1, 0, 0;
  const Eigen::VectorXd b = (Eigen::VectorXd(3) << -1.0, 2.0, 0.5).finished();
  const Eigen::VectorXd y = signConstrainedLeastSquares(A, b, {0, 0});
  EXPECT_EQ(y[0], 0.0);
  EXPECT_NEAR(y[1], 2.0, 1e-15);
  const Eigen::VectorXd freeY = signConstrainedLeastSquares(A, b, {1, 0});
  EXPECT_NEAR(freeY[0], -1.0, 1e-15);
}

}  // namespace
}  // namespace pemo::solvers::test
