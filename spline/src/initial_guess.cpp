#include "pemo/spline/initial_guess.hpp"

#include <Eigen/LU>
#include <cmath>
#include <string>
#include <vector>

#include "pemo/core/error.hpp"

namespace pemo::spline {
namespace {

// Three control points at each end carry q, q̇ = 0 and q̈ = 0 there.
constexpr int kFixedPerEnd = 3;

double smoothStep(double tau) {
  return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
}

void checkInputs(const BSplineBasis& basis, const Eigen::VectorXd& q0, const Eigen::VectorXd& qf,
                 const Eigen::MatrixXd& supportPoints, const Eigen::VectorXd& supportTimes) {
  const int n = basis.numControlPoints();
  const int numSupports = static_cast<int>(supportTimes.size());
  if (basis.degree() < 2) {
    throw InputError("spline: the initial guess needs degree ≥ 2 for zero end acceleration, got " +
                     std::to_string(basis.degree()));
  }
  if (n < 2 * kFixedPerEnd) {
    throw InputError(
        "spline: the initial guess needs at least 6 control points (zero end "
        "velocity and acceleration fix 3 at each end), got " +
        std::to_string(n));
  }
  if (q0.size() == 0 || q0.size() != qf.size()) {
    throw InputError("spline: start has " + std::to_string(q0.size()) + " joints, goal " +
                     std::to_string(qf.size()));
  }
  if (!q0.allFinite() || !qf.allFinite()) throw InputError("spline: start or goal is not finite");
  if (supportPoints.cols() != numSupports ||
      (numSupports > 0 && supportPoints.rows() != q0.size())) {
    throw InputError("spline: support points are " + std::to_string(supportPoints.rows()) + " x " +
                     std::to_string(supportPoints.cols()) + " for " + std::to_string(numSupports) +
                     " support times and " + std::to_string(q0.size()) + " joints");
  }
  if (numSupports > n - 2 * kFixedPerEnd) {
    throw InputError("spline: " + std::to_string(numSupports) +
                     " support points are too many for " + std::to_string(n) +
                     " control points (at most n - 6 = " + std::to_string(n - 2 * kFixedPerEnd) +
                     ")");
  }
  if (!supportPoints.allFinite()) throw InputError("spline: support points are not finite");
  for (int i = 0; i < numSupports; ++i) {
    if (!(supportTimes[i] > 0.0 && supportTimes[i] < 1.0)) {
      throw InputError("spline: support time " + std::to_string(i) + " = " +
                       std::to_string(supportTimes[i]) + " is not inside (0, 1)");
    }
    if (i > 0 && !(supportTimes[i] > supportTimes[i - 1])) {
      throw InputError("spline: support times are not increasing at " + std::to_string(i) + " (" +
                       std::to_string(supportTimes[i]) + " after " +
                       std::to_string(supportTimes[i - 1]) + ")");
    }
  }
}

// Sites: the support times plus extra ones, each extra placed where the spacing is widest so the
// sites stay as even as the user's choice allows (well conditioned, Schoenberg–Whitney holds
// for evenly spread sites).
Eigen::VectorXd interiorSites(const Eigen::VectorXd& supportTimes, int numSites) {
  const int numGaps = static_cast<int>(supportTimes.size()) + 1;
  std::vector<double> bounds(numGaps + 1);
  bounds.front() = 0.0;
  bounds.back() = 1.0;
  for (int i = 0; i < supportTimes.size(); ++i) bounds[i + 1] = supportTimes[i];
  std::vector<int> extra(numGaps, 0);
  for (int added = static_cast<int>(supportTimes.size()); added < numSites; ++added) {
    int widest = 0;
    for (int g = 1; g < numGaps; ++g) {
      if ((bounds[g + 1] - bounds[g]) / (extra[g] + 1) >
          (bounds[widest + 1] - bounds[widest]) / (extra[widest] + 1)) {
        widest = g;
      }
    }
    ++extra[widest];
  }
  Eigen::VectorXd sites(numSites);
  int next = 0;
  for (int g = 0; g < numGaps; ++g) {
    if (g > 0) sites[next++] = bounds[g];
    for (int e = 1; e <= extra[g]; ++e) {
      sites[next++] = bounds[g] + (bounds[g + 1] - bounds[g]) * e / (extra[g] + 1);
    }
  }
  return sites;
}

// Position at site tau: the support point itself, else the polyline through start, supports and
// goal (the smooth step when there are no supports).
Eigen::VectorXd sitePosition(double tau, const Eigen::VectorXd& q0, const Eigen::VectorXd& qf,
                             const Eigen::MatrixXd& supportPoints,
                             const Eigen::VectorXd& supportTimes) {
  const int numSupports = static_cast<int>(supportTimes.size());
  if (numSupports == 0) return q0 + smoothStep(tau) * (qf - q0);
  int segment = 0;
  while (segment < numSupports && supportTimes[segment] <= tau) ++segment;
  const double t0 = segment == 0 ? 0.0 : supportTimes[segment - 1];
  const double t1 = segment == numSupports ? 1.0 : supportTimes[segment];
  const Eigen::VectorXd p0 = segment == 0 ? q0 : Eigen::VectorXd(supportPoints.col(segment - 1));
  const Eigen::VectorXd p1 =
      segment == numSupports ? qf : Eigen::VectorXd(supportPoints.col(segment));
  return p0 + (tau - t0) / (t1 - t0) * (p1 - p0);
}

}  // namespace

InitialGuess interpolateInitialGuess(const BSplineBasis& basis, const Eigen::VectorXd& q0,
                                     const Eigen::VectorXd& qf,
                                     const Eigen::MatrixXd& supportPoints,
                                     const Eigen::VectorXd& supportTimes) {
  checkInputs(basis, q0, qf, supportPoints, supportTimes);
  const int n = basis.numControlPoints();
  const int p = basis.degree();
  const int joints = static_cast<int>(q0.size());
  const int numSites = n - 2 * kFixedPerEnd;
  const Eigen::VectorXd& knots = basis.knots();

  InitialGuess guess;
  guess.times = interiorSites(supportTimes, numSites);
  guess.points.resize(joints, numSites);
  for (int k = 0; k < numSites; ++k) {
    guess.points.col(k) = sitePosition(guess.times[k], q0, qf, supportPoints, supportTimes);
  }

  // Unknowns d_3..d_{n-4}; B-spline collocation matrices are totally positive, so the square
  // system is regular exactly when every site k lies inside the support of unknown k.
  for (int k = 0; k < numSites; ++k) {
    const int j = kFixedPerEnd + k;
    if (!(guess.times[k] > knots[j] && guess.times[k] < knots[j + p + 1])) {
      throw InputError("spline: interpolation site " + std::to_string(k) +
                       " at tau = " + std::to_string(guess.times[k]) + " lies outside (" +
                       std::to_string(knots[j]) + ", " + std::to_string(knots[j + p + 1]) +
                       "), the support of control point " + std::to_string(j) +
                       " (Schoenberg-Whitney); spread the support times more evenly");
    }
  }

  guess.controlPoints.resize(joints, n);
  guess.controlPoints.leftCols(kFixedPerEnd) = q0.replicate(1, kFixedPerEnd);
  guess.controlPoints.rightCols(kFixedPerEnd) = qf.replicate(1, kFixedPerEnd);
  if (numSites == 0) return guess;

  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(numSites, numSites);
  Eigen::MatrixXd rhs = guess.points.transpose();  // numSites x joints
  BasisValues values;
  for (int k = 0; k < numSites; ++k) {
    const int span = basis.findSpan(guess.times[k]);
    basis.basisFunctions(span, guess.times[k], values);
    for (int r = 0; r <= p; ++r) {
      const int j = span - p + r;
      const int unknown = j - kFixedPerEnd;
      if (unknown >= 0 && unknown < numSites) {
        system(k, unknown) = values[r];
      } else {
        rhs.row(k) -= values[r] * guess.controlPoints.col(j).transpose();
      }
    }
  }
  guess.controlPoints.middleCols(kFixedPerEnd, numSites) =
      Eigen::PartialPivLU<Eigen::MatrixXd>(system).solve(rhs).transpose();
  return guess;
}

InitialGuess interpolateInitialGuess(const Eigen::VectorXd& q0, const Eigen::VectorXd& qf,
                                     const Eigen::MatrixXd& supportPoints,
                                     const Eigen::VectorXd& supportTimes, int degree,
                                     int numControlPoints) {
  return interpolateInitialGuess(BSplineBasis(degree, numControlPoints), q0, qf, supportPoints,
                                 supportTimes);
}

}  // namespace pemo::spline
