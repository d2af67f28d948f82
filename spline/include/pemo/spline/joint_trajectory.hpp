#pragma once

#include <Eigen/Core>
#include <array>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/spline/bspline_basis.hpp"
#include "pemo/spline/sampled_basis.hpp"

namespace pemo::spline {

/// One row of a basis matrix: the p + 1 weights of consecutive control points
/// first..first + size - 1. Fixed size, so sensitivities cost no allocation.
struct BasisRow {
  int first = 0;
  int size = 0;
  std::array<double, kMaxDegree + 1> value{};
};

/// Joint-space trajectory of J joints on [0, t_f], one B-spline per joint sharing one basis:
///   q_i(t)   = Σ_j D(i, j) N_j(t / t_f)
///   q̇_i(t)  = (1 / t_f)   Σ_j D(i, j) N_j'(t / t_f)
///   q̈_i(t)  = (1 / t_f^2) Σ_j D(i, j) N_j''(t / t_f)
/// Units: those of D (rad or m) per second^k for the k-th derivative; t and t_f in seconds.
///
/// Sensitivities (all exact):
///  - ∂q_i^(k)(t) / ∂D(i, j) = N_j^(k)(t / t_f) / t_f^k, the same for every joint i and
///    independent of D (see controlPointSensitivity; over a grid it is SampledBasis::N[k] / t_f^k).
///  - At a fixed normalized time τ (samples that move with t_f, as in the free-final-time
///    problem): ∂q^(k)(τ t_f) / ∂t_f = −k q^(k) / t_f, i.e. 0, −q̇/t_f, −2 q̈/t_f.
class JointTrajectory {
 public:
  /// Throws InputError if the degree is 0, D is not J x n with J ≥ 1, D is not finite, or
  /// t_f is not a positive finite number.
  JointTrajectory(BSplineBasis basis, Eigen::MatrixXd controlPoints, double finalTime);

  const BSplineBasis& basis() const { return basis_; }
  /// Control points D, J x n (row i = joint i).
  const Eigen::MatrixXd& controlPoints() const { return controlPoints_; }
  double finalTime() const { return finalTime_; }
  int numJoints() const { return static_cast<int>(controlPoints_.rows()); }

  /// Replace D (same size, checked) without reallocating.
  void setControlPoints(const Eigen::Ref<const Eigen::MatrixXd>& controlPoints);
  /// Replace t_f (> 0, finite).
  void setFinalTime(double finalTime);

  /// q, q̇, q̈ (J each) at time t ∈ [0, t_f]. No heap allocation.
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                Eigen::Ref<Eigen::VectorXd> qdd) const;
  /// d^k q / dt^k (J) at time t ∈ [0, t_f], order k = 0..3. No heap allocation.
  void derivative(double t, int order, Eigen::Ref<Eigen::VectorXd> out) const;
  /// Same at normalized time τ = t / t_f ∈ [0, 1] (still a derivative with respect to t).
  void derivativeAtTau(double tau, int order, Eigen::Ref<Eigen::VectorXd> out) const;

  Eigen::VectorXd position(double t) const;
  Eigen::VectorXd velocity(double t) const;
  Eigen::VectorXd acceleration(double t) const;

  /// Over a grid: Q = D N0ᵀ, Q̇ = D N1ᵀ / t_f, Q̈ = D N2ᵀ / t_f², each J x K (column k = sample
  /// k). Needs samples.maxOrder() ≥ 2. O(K (p + 1) J), no heap allocation.
  void evaluate(const SampledBasis& samples, Eigen::Ref<Eigen::MatrixXd> q,
                Eigen::Ref<Eigen::MatrixXd> qd, Eigen::Ref<Eigen::MatrixXd> qdd) const;
  /// d^k Q / dt^k over a grid (J x K), k ≤ samples.maxOrder().
  void derivative(const SampledBasis& samples, int order, Eigen::Ref<Eigen::MatrixXd> out) const;

  /// ∂q_i^(k)(t) / ∂D(i, first + r) = value[r] (time derivative order k, already scaled by
  /// 1 / t_f^k), equal for all joints.
  BasisRow controlPointSensitivity(double t, int order) const;

  /// ∂/∂t_f of d^k q / dt^k at fixed τ: −k / t_f · d^k q / dt^k (J).
  void finalTimeSensitivity(double tau, int order, Eigen::Ref<Eigen::VectorXd> out) const;
  /// The same over a grid (J x K).
  void finalTimeSensitivity(const SampledBasis& samples, int order,
                            Eigen::Ref<Eigen::MatrixXd> out) const;

 private:
  void checkGrid(const SampledBasis& samples, int order) const;

  BSplineBasis basis_;
  Eigen::MatrixXd controlPoints_;
  double finalTime_;
};

}  // namespace pemo::spline
