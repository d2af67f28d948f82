#pragma once

/// @file optimality.hpp
/// pemo's first-order optimality certificate: the KKT conditions checked at a point with pemo's
/// own derivatives, never the backend's word. See docs/solvers.md, "The optimality certificate".

#include <string>
#include <vector>

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/solvers/nlp_problem.hpp"

namespace pemo::solvers {

/// The tolerances of the certificate (all dimensionless; docs/solvers.md gives their meaning).
struct OptimalityTolerances {
  /// Max |∇f + Jᵀλ + z|_i divided by the stationarity scale (the largest of 1, |∇f|_∞, every
  /// |λ_j| |J_j|_∞ and every |z_i|): the residual relative to the terms that must cancel.
  double stationarity = 1e-6;
  /// Max |λ_j| times row j's distance to the bound its sign names (likewise z_i and x_i's
  /// bound), divided by max(1, |f|): what moving that bound onto the point would change f by.
  double complementarity = 1e-6;
  /// Max |λ_j| |J_j|_∞ (or |z_i|) of a multiplier whose sign names an infinite bound, divided
  /// by the stationarity scale. Least-squares multipliers have the right signs by construction;
  /// a point that needs a wrong sign shows as a stationarity failure instead.
  double sign = 1e-6;
  /// A row or variable is active (may carry a least-squares multiplier) when it is within this
  /// absolute distance of a bound, in its own units; Solver::solve uses the constraint tolerance.
  double active = 1e-6;
};

/// Where the multipliers of a certificate came from.
enum class MultiplierSource {
  None,          ///< no certificate was computed
  Backend,       ///< the backend's own (Ipopt)
  LeastSquares,  ///< sign-constrained least squares on the active set, computed by pemo
};

/// "none", "backend", "least_squares".
const char* toString(MultiplierSource source);

/// The measured KKT conditions at one point, with the tolerances they were held to.
struct Optimality {
  MultiplierSource multipliers = MultiplierSource::None;
  double stationarity = 0.0;     ///< scaled, see OptimalityTolerances::stationarity
  double complementarity = 0.0;  ///< scaled, see OptimalityTolerances::complementarity
  double sign = 0.0;             ///< scaled, see OptimalityTolerances::sign
  double scale = 1.0;            ///< the stationarity scale the residual was divided by
  int activeRows = 0;            ///< rows carrying a nonzero multiplier
  int activeBounds = 0;          ///< variable bounds carrying a nonzero multiplier
  /// Least squares only: the stationarity the same active set reaches with free signs. Far
  /// below `stationarity`, it says a multiplier would need the wrong sign (an ascent direction
  /// exists). Negative when not computed.
  double freeSignStationarity = -1.0;
  OptimalityTolerances tolerances;
  bool certified = false;  ///< all three measures within their tolerances
  /// Why no certificate was computed, e.g. "the point is infeasible (...)": KKT conditions at a
  /// point that violates its constraints say nothing. Empty when computed.
  std::string notChecked;
  Eigen::VectorXd constraintMultipliers;  ///< λ used, size m (SolveResult's convention)
  Eigen::VectorXd boundMultipliers;       ///< z used, size n

  /// One line, e.g. "stationarity 3.1e-09 <= 1e-06, complementarity 0 <= 1e-06, signs 0 <= 1e-06
  /// (backend multipliers)"; "not computed" when multipliers is None, "not checked: <why>"
  /// when notChecked is set.
  std::string describe() const;
  /// The first condition that fails with its value and tolerance, e.g. "stationarity 2.3e-02 >
  /// 1e-06 (least-squares multipliers on 3 rows, 0 bounds)"; empty when certified.
  std::string failure() const;
};

/// What the certificate reads of a problem at one point x.
struct KktPoint {
  Eigen::VectorXd x, xLower, xUpper;  ///< size n
  Eigen::VectorXd c, cLower, cUpper;  ///< size m
  double f = 0.0;
  Eigen::VectorXd gradient;          ///< ∇f, size n
  std::vector<SparseEntry> entries;  ///< Jacobian structure
  Eigen::VectorXd jacobian;          ///< values in `entries` order
};

/// Evaluates `problem` (values and derivatives) at x into a KktPoint.
KktPoint evaluateKktPoint(NlpProblem& problem, const Eigen::VectorXd& x);

/// Measures the KKT conditions at `point` with the given multipliers (sizes m and n).
Optimality checkMultipliers(const KktPoint& point, const Eigen::VectorXd& constraintMultipliers,
                            const Eigen::VectorXd& boundMultipliers,
                            const OptimalityTolerances& tolerances);

/// Computes multipliers by sign-constrained least squares on the active set (rows and bounds
/// within tolerances.active of a bound; equality rows and fixed variables take either sign),
/// minimizing |∇f + Jᵀλ + z|, and measures the KKT conditions with them.
Optimality checkLeastSquares(const KktPoint& point, const OptimalityTolerances& tolerances);

/// The certificate: the given multipliers if there are any and they certify x, otherwise
/// least-squares ones (interior-point multipliers that are slightly off must not refuse a KKT
/// point: the conditions ask only that some multipliers exist). Empty multipliers: least squares.
Optimality certifyOptimality(const KktPoint& point, const Eigen::VectorXd& constraintMultipliers,
                             const Eigen::VectorXd& boundMultipliers,
                             const OptimalityTolerances& tolerances);

}  // namespace pemo::solvers
