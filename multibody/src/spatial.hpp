#pragma once
// Spatial vectors of the derivative pass, world frame, at the world origin, ordered
// (linear, angular) like the wrenches: motion m = (v, w), force f = (f, n).

#include <Eigen/Core>

#include "pemo/multibody/data.hpp"

namespace pemo::multibody::detail {

/// Motion cross product x × y (derivative of y carried along with velocity x).
EIGEN_ALWAYS_INLINE Vector6d crossMotion(const Vector6d& x, const Vector6d& y) {
  Vector6d r;
  r.head<3>() = x.tail<3>().cross(y.head<3>()) + x.head<3>().cross(y.tail<3>());
  r.tail<3>() = x.tail<3>().cross(y.tail<3>());
  return r;
}

/// Force cross product x ×* f = -(x×)^T f.
EIGEN_ALWAYS_INLINE Vector6d crossForce(const Vector6d& x, const Vector6d& f) {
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

/// b = B = (v×*) I - I (v×) for a spatial inertia I = [m E, -h~; h~, theta] at the origin.
/// With P = I (v×) and (v×*) = -(v×)^T, B = -(P + P^T). Writing v = (u, w) and using
/// a~ b~ = b a^T - (a.b) E for the skew products, the blocks are
///   B11 = 0,  B12 = B21^T = (h × w - m u)~,
///   B22 = -(theta w~ + (theta w~)^T) - (u h^T + h u^T) + 2 (h.u) E.
inline void velocityProductMatrix(Matrix6d& b, double m, const Eigen::Vector3d& h,
                                  const Eigen::Matrix3d& theta, const Vector6d& v) {
  const Eigen::Vector3d u = v.head<3>(), w = v.tail<3>();
  const Eigen::Matrix3d tw = theta * skew(w);
  const Eigen::Matrix3d uh = u * h.transpose();
  b.topLeftCorner<3, 3>().setZero();
  b.topRightCorner<3, 3>() = skew(h.cross(w) - m * u);
  b.bottomLeftCorner<3, 3>() = b.topRightCorner<3, 3>().transpose();
  b.bottomRightCorner<3, 3>() = -(tw + tw.transpose() + uh + uh.transpose());
  b.bottomRightCorner<3, 3>().diagonal().array() += 2.0 * h.dot(u);
}

}  // namespace pemo::multibody::detail
