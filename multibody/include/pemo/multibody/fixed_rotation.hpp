#pragma once
/// @file fixed_rotation.hpp
/// A constant rotation that the dynamics recursions apply to many vectors per call.

#include <Eigen/Core>

#include <array>

#include "pemo/core/eigen_abi.hpp"

namespace pemo::multibody {

/// Constant 3 x 3 rotation, applied as a signed permutation when it is one exactly.
/// URDF arms mostly have coordinate axes and zero or axis-swapping origins, so most of the
/// recursion's constant frame changes are exact signed permutations. Applying those as three
/// signed picks instead of a 3 x 3 product removes most of the flops per joint.
class FixedRotation {
 public:
  FixedRotation() : FixedRotation(Eigen::Matrix3d::Identity()) {}
  /// Takes @p r as is; it is used as a permutation only if every entry is exactly 0 or ±1.
  explicit FixedRotation(const Eigen::Matrix3d& r);

  const Eigen::Matrix3d& matrix() const { return r_; }
  bool isPermutation() const { return permutation_; }

  /// r x
  EIGEN_ALWAYS_INLINE Eigen::Vector3d apply(const Eigen::Vector3d& x) const {
    if (!permutation_) return r_ * x;
    return Eigen::Vector3d(sign_[0] * x[pick_[0]], sign_[1] * x[pick_[1]], sign_[2] * x[pick_[2]]);
  }
  /// r^T x
  EIGEN_ALWAYS_INLINE Eigen::Vector3d applyTransposed(const Eigen::Vector3d& x) const {
    if (!permutation_) return r_.transpose() * x;
    return Eigen::Vector3d(signT_[0] * x[pickT_[0]], signT_[1] * x[pickT_[1]],
                           signT_[2] * x[pickT_[2]]);
  }

 private:
  Eigen::Matrix3d r_;
  bool permutation_ = false;
  // (r x)_i = sign_[i] x[pick_[i]], (r^T x)_j = signT_[j] x[pickT_[j]].
  std::array<int, 3> pick_{}, pickT_{};
  std::array<double, 3> sign_{}, signT_{};
};

}  // namespace pemo::multibody
