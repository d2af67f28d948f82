#pragma once

// Shared fixtures of the spline tests: the bases they sweep, sample points that keep finite
// differences off the knots, and de Boor's algorithm as an evaluation independent of the basis
// functions under test.

#include <Eigen/Core>
#include <cmath>
#include <random>
#include <vector>

#include "pemo/spline/bspline_basis.hpp"

namespace pemo::spline::test {

inline Eigen::VectorXd clampedKnots(int degree, const std::vector<double>& interior) {
  Eigen::VectorXd knots(interior.size() + 2 * (degree + 1));
  knots.head(degree + 1).setZero();
  for (size_t i = 0; i < interior.size(); ++i) knots[degree + 1 + i] = interior[i];
  knots.tail(degree + 1).setOnes();
  return knots;
}

/// Uniform and non-uniform bases of every degree the module is used with, including repeated
/// interior knots (continuity below C^{p-1}).
inline std::vector<BSplineBasis> testBases() {
  return {
      BSplineBasis(4, 20),
      BSplineBasis(1, 6),
      BSplineBasis(2, 9),
      BSplineBasis(3, 4),
      BSplineBasis(5, 11),
      BSplineBasis(7, 12),
      BSplineBasis(3, clampedKnots(3, {0.1, 0.25, 0.25, 0.5, 0.8, 0.95})),
      BSplineBasis(4, clampedKnots(4, {0.05, 0.3, 0.31, 0.6, 0.6, 0.9})),
      BSplineBasis(2, clampedKnots(2, {0.2, 0.6, 0.6, 0.7})),
  };
}

/// `count` random parameters in [0, 1], each at least `margin` from every knot, so that a
/// central difference of half-width < margin never straddles a break.
inline std::vector<double> pointsAwayFromKnots(const BSplineBasis& basis, int count, double margin,
                                               unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<double> points;
  while (static_cast<int>(points.size()) < count) {
    const double u = uniform(rng);
    bool clear = true;
    for (int i = 0; i < basis.knots().size(); ++i) {
      if (std::abs(u - basis.knots()[i]) < margin) clear = false;
    }
    if (clear) points.push_back(u);
  }
  return points;
}

inline Eigen::MatrixXd randomMatrix(int rows, int cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-2.0, 2.0);
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) m(i, j) = uniform(rng);
  }
  return m;
}

/// de Boor's algorithm: repeated convex combinations of control points, never forming a basis
/// function. Span found by linear search (right-continuous, last span at u = 1).
inline double deBoor(int degree, const Eigen::VectorXd& knots, const Eigen::VectorXd& coefficients,
                     double u) {
  const int n = static_cast<int>(coefficients.size());
  int span = degree;
  while (span < n - 1 && u >= knots[span + 1]) ++span;
  std::vector<double> d(degree + 1);
  for (int j = 0; j <= degree; ++j) d[j] = coefficients[span - degree + j];
  for (int r = 1; r <= degree; ++r) {
    for (int j = degree; j >= r; --j) {
      const int i = span - degree + j;
      const double alpha = (u - knots[i]) / (knots[i + degree + 1 - r] - knots[i]);
      d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];
    }
  }
  return d[degree];
}

}  // namespace pemo::spline::test
