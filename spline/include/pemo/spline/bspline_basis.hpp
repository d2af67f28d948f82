#pragma once

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"

namespace pemo::spline {

/// Highest degree supported. Fixed so that basis evaluation needs no heap allocation.
inline constexpr int kMaxDegree = 7;
/// Highest derivative order of the basis functions that can be evaluated (q, q̇, q̈, jerk).
inline constexpr int kMaxDerivativeOrder = 3;

/// The p + 1 basis functions that are nonzero on one knot span:
/// `values(r) = N_{span - p + r, p}(u)`, r = 0..p (entries beyond p are unused).
using BasisValues = Eigen::Matrix<double, kMaxDegree + 1, 1>;

/// Their derivatives: `ders(k, r) = d^k/du^k N_{span - p + r, p}(u)`, k = 0..order, r = 0..p.
using BasisDerivatives = Eigen::Matrix<double, kMaxDerivativeOrder + 1, kMaxDegree + 1>;

/// Clamped B-spline basis of degree p with n functions N_0..N_{n-1} on the parameter domain
/// [0, 1] (normalized time τ = t / t_f). Immutable once built.
///
/// The knot vector has n + p + 1 entries: p + 1 zeros, non-decreasing interior knots strictly
/// inside (0, 1), p + 1 ones. An interior knot may repeat up to p + 1 times (the basis is then
/// discontinuous there; at most p keeps the curve continuous). Degree 0 is accepted because the
/// hodograph of a degree-1 spline has it; trajectories need p ≥ 1.
class BSplineBasis {
 public:
  /// Uniform clamped knots. Throws InputError unless 0 ≤ degree ≤ kMaxDegree and
  /// numControlPoints ≥ degree + 1.
  explicit BSplineBasis(int degree = 4, int numControlPoints = 20);

  /// User knots (full vector, n + p + 1 entries, so n = knots.size() - degree - 1). Throws
  /// InputError naming the offending index for non-finite, decreasing or unclamped knots, or
  /// an interior knot repeated more than p + 1 times.
  BSplineBasis(int degree, const Eigen::VectorXd& knots);

  int degree() const { return degree_; }
  int numControlPoints() const { return numControlPoints_; }
  /// Knot vector, n + p + 1 entries, normalized to [0, 1].
  const Eigen::VectorXd& knots() const { return knots_; }
  /// Largest multiplicity of a knot strictly inside (0, 1); 0 if there is none.
  int maxInteriorMultiplicity() const;

  /// Index i of the knot span [u_i, u_{i+1}) holding u, p ≤ i ≤ n - 1 (u = 1 belongs to the
  /// last non-empty span). Basis functions i - p..i are the nonzero ones there. Values within
  /// 1e-12 outside [0, 1] are clamped (rounding of t / t_f); farther ones throw InputError.
  int findSpan(double u) const;

  /// The p + 1 nonzero basis functions at u on span `span` (The NURBS Book A2.2).
  /// No heap allocation. `span` must come from findSpan(u).
  void basisFunctions(int span, double u, BasisValues& values) const;

  /// Basis functions and their derivatives with respect to u up to `order` (0..3), rows
  /// above min(order, p) but ≤ order set to 0 (The NURBS Book A2.3). No heap allocation.
  void basisDerivatives(int span, double u, int order, BasisDerivatives& ders) const;

  /// findSpan + basisDerivatives; returns the span.
  int evaluate(double u, int order, BasisDerivatives& ders) const;

 private:
  double clampParameter(double u) const;

  int degree_;
  int numControlPoints_;
  Eigen::VectorXd knots_;
};

}  // namespace pemo::spline
