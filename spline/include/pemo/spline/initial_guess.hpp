#pragma once

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/spline/bspline_basis.hpp"

namespace pemo::spline {

/// Result of interpolateInitialGuess: control points plus the sites it passes through.
struct InitialGuess {
  /// D, J x n, in the basis it was computed for.
  Eigen::MatrixXd controlPoints;
  /// Interior interpolation sites τ (n − 6, increasing, in (0, 1)): the user's support times
  /// and the added ones.
  Eigen::VectorXd times;
  /// Positions at those sites (J x (n − 6)).
  Eigen::MatrixXd points;
};

/// The paper's initial guess (§4): a spline in `basis` through q0 at τ = 0, the support points
/// at their times and qf at τ = 1, with zero velocity and acceleration at both ends.
///
/// Global interpolation with end derivatives (The NURBS Book §9.2), but in the given basis
/// rather than in knots averaged from the parameters, so that the guess lives in the basis the
/// optimizer uses. The six end conditions fix d_0 = d_1 = d_2 = q0 and d_{n-3} = d_{n-2} =
/// d_{n-1} = qf exactly (so BoundaryMap::restrict loses nothing); the remaining n − 6 points
/// interpolate n − 6 interior sites. When the user gives s < n − 6 support points, sites are
/// added inside the widest gaps between 0, the support times and 1, at positions on the
/// piecewise-linear path (in τ) through start, supports and goal; with no support point at all
/// they lie on the straight line q0 + s(τ)(qf − q0) with the smooth step
/// s = 10τ³ − 15τ⁴ + 6τ⁵, so the default guess is monotone without overshoot.
///
/// supportPoints: J x s (s = 0 allowed, any row count then), supportTimes: s, strictly
/// increasing inside (0, 1). Throws InputError for: degree < 2, size mismatches, non-finite
/// values, times not strictly increasing or outside (0, 1), more than n − 6 support points, or
/// sites that violate the Schoenberg–Whitney condition of the basis (system singular; names
/// the site).
InitialGuess interpolateInitialGuess(const BSplineBasis& basis, const Eigen::VectorXd& q0,
                                     const Eigen::VectorXd& qf,
                                     const Eigen::MatrixXd& supportPoints,
                                     const Eigen::VectorXd& supportTimes);

/// Same with uniform clamped knots of the given degree (default 4) and n (default 20).
InitialGuess interpolateInitialGuess(const Eigen::VectorXd& q0, const Eigen::VectorXd& qf,
                                     const Eigen::MatrixXd& supportPoints,
                                     const Eigen::VectorXd& supportTimes, int degree = 4,
                                     int numControlPoints = 20);

}  // namespace pemo::spline
