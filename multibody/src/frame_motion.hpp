#pragma once
// The frame algebra of frame_kinematics.cpp written over the scalar, so that the exact first
// derivatives in double and their forward-mode derivatives (frame_second_derivatives.cpp)
// are one piece of code. Spatial vectors are (linear at the root origin, angular), root frame.

#include <Eigen/Core>

namespace pemo::multibody::detail {

template <class T>
using Motion = Eigen::Matrix<T, 6, 1>;
template <class T>
using Point = Eigen::Matrix<T, 3, 1>;

/// Motion cross product x × y.
template <class T>
Motion<T> cross(const Motion<T>& x, const Motion<T>& y) {
  Motion<T> r;
  r.template head<3>() = x.template tail<3>().cross(y.template head<3>()) +
                         x.template head<3>().cross(y.template tail<3>());
  r.template tail<3>() = x.template tail<3>().cross(y.template tail<3>());
  return r;
}

/// Linear velocity at point p of a spatial motion given at the root origin.
template <class T>
Point<T> atPoint(const Motion<T>& m, const Point<T>& p) {
  return m.template head<3>() + m.template tail<3>().cross(p);
}

/// Velocity and acceleration of a body one joint further down: joint screw s moving at
/// (qd, qdd), v and a that of the parent body on entry.
template <class T, class R>
void stepMotion(const Motion<T>& s, const T& qd, const R& qdd, Motion<T>& v, Motion<T>& a) {
  v += s * qd;
  a += s * qdd + cross(v, s) * qd;
}

/// One joint's columns of the frame's derivatives (point quantities at the frame origin p):
/// d velocity / d q, d acceleration / d q and d acceleration / d qd.
template <class T>
struct FrameColumns {
  Motion<T> dvelocity_dq, dacceleration_dq, dacceleration_dqd;
};

// Moving q_l turns everything beyond joint l rigidly about its screw s_l, so a spatial
// quantity X carried by that part changes by s_l x X. With V_l, A_l the velocity and
// acceleration of joint l's child body and V, A those of the frame's body:
//   dV/dq_l   = s_l x (V - V_l)
//   dA/dq_l   = s_l x (A - A_l - V_l x (V - V_l)) + V_l x (s_l x (V - V_l))
//   dA/dqd_l  = s_l x (V - V_l) + V_l x s_l
// and the frame origin's point quantities follow from v_p = v + w x p,
// a_p = a + dw x p + w x v_p.
/// @p jp is the point Jacobian's column of joint l (atPoint(s, p)), @p vp the point velocity.
template <class T>
void frameColumns(const Motion<T>& s, const Motion<T>& vl, const Motion<T>& al, const Motion<T>& v,
                  const Motion<T>& a, const Point<T>& p, const Point<T>& vp, const Point<T>& jp,
                  FrameColumns<T>& out) {
  const Point<T> w = v.template tail<3>();
  const Point<T> dw = a.template tail<3>();
  const Motion<T> beyond = v - vl;  // velocity of the body relative to joint l's child body
  const Motion<T> dV = cross(s, beyond);
  const Motion<T> dA = cross(s, Motion<T>(a - al - cross(vl, beyond))) + cross(vl, dV);
  const Motion<T> dAd = dV + cross(vl, s);
  const Point<T> dvp = atPoint(dV, p) + w.cross(jp);
  const Point<T> dwv = dV.template tail<3>();
  out.dvelocity_dq << dvp, dwv;
  out.dacceleration_dq << atPoint(dA, p) + dw.cross(jp) + dwv.cross(vp) + w.cross(dvp),
      dA.template tail<3>();
  out.dacceleration_dqd << atPoint(dAd, p) + s.template tail<3>().cross(vp) + w.cross(jp),
      dAd.template tail<3>();
}

}  // namespace pemo::multibody::detail
