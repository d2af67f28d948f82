#include "piecewise_motion.hpp"

#include <algorithm>

namespace pemo::app {
namespace {

using Coefficients = Eigen::Matrix<double, Eigen::Dynamic, 6>;

// Second derivatives of the natural cubic spline through y at the knots t (tridiagonal system,
// Thomas algorithm; diagonally dominant, so no pivoting).
Eigen::VectorXd naturalSecondDerivatives(const Eigen::VectorXd& t, const Eigen::VectorXd& y) {
  const Eigen::Index n = t.size();
  Eigen::VectorXd m = Eigen::VectorXd::Zero(n);
  if (n < 3) return m;
  Eigen::VectorXd diag(n), rhs(n), upper(n);
  for (Eigen::Index k = 1; k + 1 < n; ++k) {
    const double h0 = t[k] - t[k - 1];
    const double h1 = t[k + 1] - t[k];
    diag[k] = 2.0 * (h0 + h1);
    upper[k] = h1;
    rhs[k] = 6.0 * ((y[k + 1] - y[k]) / h1 - (y[k] - y[k - 1]) / h0);
    if (k > 1) {
      const double w = h0 / diag[k - 1];
      diag[k] -= w * upper[k - 1];
      rhs[k] -= w * rhs[k - 1];
    }
  }
  for (Eigen::Index k = n - 2; k >= 1; --k)
    m[k] = (rhs[k] - (k + 2 < n ? upper[k] * m[k + 1] : 0.0)) / diag[k];
  return m;
}

}  // namespace

const char* toString(Interpolation method) {
  switch (method) {
    case Interpolation::QuinticHermite:
      return "piecewise quintic Hermite through positions, velocities and accelerations";
    case Interpolation::CubicHermite:
      return "piecewise cubic Hermite through positions and velocities";
    case Interpolation::NaturalCubic:
      return "natural cubic spline through the positions";
  }
  return "?";
}

PiecewiseMotion::PiecewiseMotion(const GivenTrajectory& g)
    : method_(g.qd.cols() == 0    ? Interpolation::NaturalCubic
              : g.qdd.cols() == 0 ? Interpolation::CubicHermite
                                  : Interpolation::QuinticHermite),
      t_(g.t) {
  const Eigen::Index J = g.q.rows();
  const Eigen::Index N = g.t.size();
  std::vector<Eigen::VectorXd> curvature;
  if (method_ == Interpolation::NaturalCubic)
    for (Eigen::Index j = 0; j < J; ++j)
      curvature.push_back(naturalSecondDerivatives(g.t, g.q.row(j).transpose()));
  coefficients_.assign(static_cast<std::size_t>(N - 1), Coefficients::Zero(J, 6));
  for (Eigen::Index k = 0; k + 1 < N; ++k) {
    const double h = g.t[k + 1] - g.t[k];
    Coefficients& c = coefficients_[static_cast<std::size_t>(k)];
    for (Eigen::Index j = 0; j < J; ++j) {
      const double p0 = g.q(j, k), p1 = g.q(j, k + 1);
      c(j, 0) = p0;
      if (method_ == Interpolation::NaturalCubic) {
        const double m0 = curvature[static_cast<std::size_t>(j)][k];
        const double m1 = curvature[static_cast<std::size_t>(j)][k + 1];
        c(j, 1) = (p1 - p0) / h - h * (2.0 * m0 + m1) / 6.0;
        c(j, 2) = m0 / 2.0;
        c(j, 3) = (m1 - m0) / (6.0 * h);
        continue;
      }
      const double v0 = g.qd(j, k), v1 = g.qd(j, k + 1);
      c(j, 1) = v0;
      if (method_ == Interpolation::CubicHermite) {
        c(j, 2) = (3.0 * (p1 - p0) / h - 2.0 * v0 - v1) / h;
        c(j, 3) = (2.0 * (p0 - p1) / h + v0 + v1) / (h * h);
        continue;
      }
      const double a0 = g.qdd(j, k), a1 = g.qdd(j, k + 1);
      const double dp = p1 - p0;
      c(j, 2) = a0 / 2.0;
      c(j, 3) =
          (20.0 * dp - (8.0 * v1 + 12.0 * v0) * h - (3.0 * a0 - a1) * h * h) / (2.0 * h * h * h);
      c(j, 4) = (-30.0 * dp + (14.0 * v1 + 16.0 * v0) * h + (3.0 * a0 - 2.0 * a1) * h * h) /
                (2.0 * h * h * h * h);
      c(j, 5) = (12.0 * dp - 6.0 * (v1 + v0) * h + (a1 - a0) * h * h) / (2.0 * h * h * h * h * h);
    }
  }
}

void PiecewiseMotion::evaluate(double t, Eigen::Ref<Eigen::VectorXd> q,
                               Eigen::Ref<Eigen::VectorXd> qd, Eigen::Ref<Eigen::VectorXd> qdd,
                               Eigen::Ref<Eigen::VectorXd> qddd) const {
  const auto last = static_cast<std::ptrdiff_t>(coefficients_.size()) - 1;
  const std::ptrdiff_t k = std::clamp<std::ptrdiff_t>(
      std::upper_bound(t_.data(), t_.data() + t_.size(), t) - t_.data() - 1, 0, last);
  const double s = t - t_[k];
  const Coefficients& c = coefficients_[static_cast<std::size_t>(k)];
  // Horner's rule for the polynomial and its first three derivatives.
  q = c.col(5);
  qd = 5.0 * c.col(5);
  qdd = 20.0 * c.col(5);
  qddd = 60.0 * c.col(5);
  for (int i = 4; i >= 0; --i) {
    q = q * s + c.col(i);
    if (i >= 1) qd = qd * s + static_cast<double>(i) * c.col(i);
    if (i >= 2) qdd = qdd * s + static_cast<double>(i * (i - 1)) * c.col(i);
    if (i >= 3) qddd = qddd * s + static_cast<double>(i * (i - 1) * (i - 2)) * c.col(i);
  }
}

}  // namespace pemo::app
