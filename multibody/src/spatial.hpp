#pragma once
// Spatial vectors of the derivative pass, world frame, at the world origin, ordered
// (linear, angular) like the wrenches: motion m = (v, w), force f = (f, n).

#include <Eigen/Core>

#include "pemo/multibody/data.hpp"

namespace pemo::multibody::detail {

/// Motion cross product x × y (derivative of y carried along with velocity x).
inline Vector6d crossMotion(const Vector6d& x, const Vector6d& y) {
  Vector6d r;
  r.head<3>() = x.tail<3>().cross(y.head<3>()) + x.head<3>().cross(y.tail<3>());
  r.tail<3>() = x.tail<3>().cross(y.tail<3>());
  return r;
}

/// Force cross product x ×* f = -(x×)^T f.
inline Vector6d crossForce(const Vector6d& x, const Vector6d& f) {
  Vector6d r;
  r.head<3>() = x.tail<3>().cross(f.head<3>());
  r.tail<3>() = x.tail<3>().cross(f.tail<3>()) + x.head<3>().cross(f.head<3>());
  return r;
}

inline Eigen::Matrix3d skew(const Eigen::Vector3d& x) {
  Eigen::Matrix3d s;
  s << 0, -x.z(), x.y(), x.z(), 0, -x.x(), -x.y(), x.x(), 0;
  return s;
}

/// The 6 x 6 matrix of y -> x × y.
inline Matrix6d crossMotionMatrix(const Vector6d& x) {
  Matrix6d m;
  const Eigen::Matrix3d w = skew(x.tail<3>());
  m << w, skew(x.head<3>()), Eigen::Matrix3d::Zero(), w;
  return m;
}

}  // namespace pemo::multibody::detail
