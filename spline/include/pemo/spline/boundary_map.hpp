#pragma once

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"

namespace pemo::spline {

/// The boundary conditions (8)–(11) of the paper as a map between the optimizer's free
/// variables x and all control points D (J x n).
///
/// A clamped spline starts at d_0 and leaves it along d_1 − d_0, so
///   q(0) = q0, q̇(0) = 0   ⇔  d_0 = d_1 = q0,      q(t_f) = qf, q̇(t_f) = 0 ⇔ d_{n-2} = d_{n-1} =
///   qf,
/// and with zeroEndAcceleration also d_2 = q0, d_{n-3} = qf (q̈ = 0 at both ends). These hold
/// for every clamped knot vector and degree ≥ 1 (≥ 2 for the acceleration), so the conditions
/// become fixed control points, not constraints.
///
/// With a free goal (a goal given as a link pose) the goal's control points are free too, and
/// the conditions d_{n-2} = d_{n-1} (and d_{n-3}) become rows of the problem.
///
/// x is joint-major: joint 0's free points d_{0,f}..d_{0,n-1-g}, then joint 1's, ... where f =
/// numFixedPerEnd() and g = numFixedAtGoal(). Since D(i, j) = x[k] or a constant, ∂D/∂x is a 0/1
/// selection given by index(k).
class BoundaryMap {
 public:
  struct Index {
    int joint;
    int point;
  };

  /// Throws InputError if q0 and qf differ in size, are empty or not finite, or n leaves no
  /// free control point (n < 5, or n < 7 with zero end acceleration).
  BoundaryMap(int numControlPoints, Eigen::VectorXd q0, Eigen::VectorXd qf,
              bool zeroEndAcceleration = false, bool freeGoal = false);

  int numJoints() const { return static_cast<int>(q0_.size()); }
  int numControlPoints() const { return numControlPoints_; }
  /// Fixed control points at each end per joint: 2, or 3 with zero end acceleration.
  int numFixedPerEnd() const { return zeroEndAcceleration_ ? 3 : 2; }
  /// Fixed control points at the goal end: numFixedPerEnd(), or 0 with a free goal.
  int numFixedAtGoal() const { return freeGoal_ ? 0 : numFixedPerEnd(); }
  bool freeGoal() const { return freeGoal_; }
  int numFreePerJoint() const { return numControlPoints_ - numFixedPerEnd() - numFixedAtGoal(); }
  int numFree() const { return numJoints() * numFreePerJoint(); }
  bool zeroEndAcceleration() const { return zeroEndAcceleration_; }
  const Eigen::VectorXd& start() const { return q0_; }
  const Eigen::VectorXd& goal() const { return qf_; }

  /// D (J x n) from x (numFree); sizes checked. No heap allocation.
  void expand(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::MatrixXd> D) const;
  Eigen::MatrixXd expand(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  /// The free entries of D (J x n, checked) as x; the fixed entries of D are ignored.
  Eigen::VectorXd restrict(const Eigen::Ref<const Eigen::MatrixXd>& D) const;

  /// Free variable k (0 ≤ k < numFree) → (joint, control point).
  Index index(int k) const;
  /// Control point (joint, point) → free variable index, or −1 if it is fixed.
  int freeIndex(int joint, int point) const;

 private:
  int numControlPoints_;
  Eigen::VectorXd q0_;
  Eigen::VectorXd qf_;
  bool zeroEndAcceleration_;
  bool freeGoal_;
};

}  // namespace pemo::spline
