#include "pemo/spline/bspline_basis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "pemo/core/error.hpp"

namespace pemo::spline {
namespace {

// Rounding of t / t_f may land a hair outside [0, 1]; anything farther is a caller bug.
constexpr double kParameterTolerance = 1e-12;

void checkDegree(int degree) {
  if (degree < 0 || degree > kMaxDegree) {
    throw InputError("spline: degree " + std::to_string(degree) + " outside 0.." +
                     std::to_string(kMaxDegree));
  }
}

Eigen::VectorXd uniformClampedKnots(int degree, int numControlPoints) {
  if (numControlPoints < degree + 1) {
    throw InputError("spline: " + std::to_string(numControlPoints) +
                     " control points are too few for degree " + std::to_string(degree) +
                     " (need at least " + std::to_string(degree + 1) + ")");
  }
  const int numKnots = numControlPoints + degree + 1;
  const int numSpans = numControlPoints - degree;
  Eigen::VectorXd knots(numKnots);
  for (int i = 0; i < numKnots; ++i) {
    const int interior = std::clamp(i - degree, 0, numSpans);
    knots[i] = static_cast<double>(interior) / numSpans;
  }
  return knots;
}

void validateKnots(int degree, const Eigen::VectorXd& knots) {
  const auto at = [](int i) { return "knot " + std::to_string(i); };
  const int numKnots = static_cast<int>(knots.size());
  if (numKnots < 2 * degree + 2) {
    throw InputError("spline: " + std::to_string(numKnots) + " knots are too few for degree " +
                     std::to_string(degree) + " (need at least " + std::to_string(2 * degree + 2) +
                     ")");
  }
  for (int i = 0; i < numKnots; ++i) {
    if (!std::isfinite(knots[i])) throw InputError("spline: " + at(i) + " is not finite");
    if (i > 0 && knots[i] < knots[i - 1]) {
      throw InputError("spline: knots decrease at " + at(i) + " (" + std::to_string(knots[i]) +
                       " < " + std::to_string(knots[i - 1]) + ")");
    }
  }
  for (int i = 0; i <= degree; ++i) {
    if (knots[i] != 0.0 || knots[numKnots - 1 - i] != 1.0) {
      throw InputError("spline: knots must be clamped on [0, 1]: the first and last " +
                       std::to_string(degree + 1) + " must be 0 and 1");
    }
  }
  // Clamping fixes the end multiplicities at exactly p + 1; one more would give a basis
  // function that vanishes identically.
  if (knots[degree + 1] == 0.0 || knots[numKnots - degree - 2] == 1.0) {
    throw InputError("spline: knots 0 and 1 may repeat only " + std::to_string(degree + 1) +
                     " times");
  }
  int multiplicity = 1;
  for (int i = degree + 2; i < numKnots - degree - 1; ++i) {
    multiplicity = knots[i] == knots[i - 1] ? multiplicity + 1 : 1;
    if (multiplicity > degree + 1) {
      throw InputError("spline: interior " + at(i) + " = " + std::to_string(knots[i]) +
                       " repeats more than degree + 1 = " + std::to_string(degree + 1) + " times");
    }
  }
}

}  // namespace

BSplineBasis::BSplineBasis(int degree, int numControlPoints)
    : degree_(degree), numControlPoints_(numControlPoints) {
  checkDegree(degree);
  knots_ = uniformClampedKnots(degree, numControlPoints);
}

BSplineBasis::BSplineBasis(int degree, const Eigen::VectorXd& knots) : degree_(degree) {
  checkDegree(degree);
  validateKnots(degree, knots);
  knots_ = knots;
  numControlPoints_ = static_cast<int>(knots.size()) - degree - 1;
}

int BSplineBasis::maxInteriorMultiplicity() const {
  int best = 0;
  int multiplicity = 0;
  for (int i = degree_ + 1; i < numControlPoints_; ++i) {
    multiplicity = (i > degree_ + 1 && knots_[i] == knots_[i - 1]) ? multiplicity + 1 : 1;
    best = std::max(best, multiplicity);
  }
  return best;
}

double BSplineBasis::clampParameter(double u) const {
  if (!(u >= -kParameterTolerance && u <= 1.0 + kParameterTolerance)) {
    throw InputError("spline: parameter " + std::to_string(u) + " outside [0, 1]");
  }
  return std::clamp(u, 0.0, 1.0);
}

int BSplineBasis::findSpan(double u) const {
  u = clampParameter(u);
  const int n = numControlPoints_;
  if (u >= knots_[n]) return n - 1;
  // Binary search for u_low ≤ u < u_high over the spans p..n-1 (The NURBS Book A2.1).
  int low = degree_;
  int high = n;
  while (high - low > 1) {
    const int mid = (low + high) / 2;
    if (u < knots_[mid]) {
      high = mid;
    } else {
      low = mid;
    }
  }
  return low;
}

void BSplineBasis::basisFunctions(int span, double u, BasisValues& values) const {
  // Cox–de Boor triangle built in place, one degree at a time (The NURBS Book A2.2).
  const int p = degree_;
  std::array<double, kMaxDegree + 1> left{};
  std::array<double, kMaxDegree + 1> right{};
  values.setZero();
  values[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - knots_[span + 1 - j];
    right[j] = knots_[span + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = values[r] / (right[r + 1] + left[j - r]);
      values[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    values[j] = saved;
  }
}

void BSplineBasis::basisDerivatives(int span, double u, int order, BasisDerivatives& ders) const {
  if (order < 0 || order > kMaxDerivativeOrder) {
    throw InputError("spline: derivative order " + std::to_string(order) + " outside 0.." +
                     std::to_string(kMaxDerivativeOrder));
  }
  const int p = degree_;
  // ndu holds the basis functions of every degree (upper triangle) and the knot differences
  // (lower triangle) so derivatives reuse them (The NURBS Book A2.3).
  double ndu[kMaxDegree + 1][kMaxDegree + 1];
  double left[kMaxDegree + 1];
  double right[kMaxDegree + 1];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - knots_[span + 1 - j];
    right[j] = knots_[span + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  ders.setZero();
  for (int r = 0; r <= p; ++r) ders(0, r) = ndu[r][p];

  const int top = std::min(order, p);
  // a[s] holds the coefficients of the k-th derivative as a combination of degree p - k
  // functions; two rows alternate between consecutive k.
  double a[2][kMaxDegree + 1];
  for (int r = 0; r <= p; ++r) {
    int s1 = 0;
    int s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= top; ++k) {
      double d = 0.0;
      const int rk = r - k;
      const int pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders(k, r) = d;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for (int k = 1; k <= top; ++k) {
    for (int r = 0; r <= p; ++r) ders(k, r) *= factor;
    factor *= (p - k);
  }
}

int BSplineBasis::evaluate(double u, int order, BasisDerivatives& ders) const {
  const int span = findSpan(u);
  basisDerivatives(span, clampParameter(u), order, ders);
  return span;
}

}  // namespace pemo::spline
