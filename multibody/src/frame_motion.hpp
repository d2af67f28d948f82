#pragma once
// The frame algebra of frame_kinematics.cpp written over "lanes", so that the exact first
// derivatives and their forward-mode derivatives (frame_second_derivatives.cpp) are one piece
// of code. A quantity with L lanes is a matrix of L columns: column 0 its value, columns 1..L-1
// its derivatives along L-1 directions (dual numbers); L = 1 is plain double. Spatial vectors
// are (linear at the root origin, angular), root frame.

#include <Eigen/Core>

namespace pemo::multibody::detail {

template <int L>
using Motion = Eigen::Matrix<double, 6, L>;
template <int L>
using Point = Eigen::Matrix<double, 3, L>;

/// x × y of 3-vectors, with the product rule along the lanes.
template <int L>
Point<L> cross(const Point<L>& x, const Point<L>& y) {
  Point<L> r;
  r.col(0) = x.col(0).cross(y.col(0));
  for (int t = 1; t < L; ++t) r.col(t) = x.col(t).cross(y.col(0)) + x.col(0).cross(y.col(t));
  return r;
}

template <int L>
Point<L> linear(const Motion<L>& m) {
  return m.template topRows<3>();
}
template <int L>
Point<L> angular(const Motion<L>& m) {
  return m.template bottomRows<3>();
}

/// Motion cross product x × y.
template <int L>
Motion<L> cross(const Motion<L>& x, const Motion<L>& y) {
  Motion<L> r;
  r << cross<L>(angular(x), linear(y)) + cross<L>(linear(x), angular(y)),
      cross<L>(angular(x), angular(y));
  return r;
}

/// Linear velocity at point p of a spatial motion given at the root origin.
template <int L>
Point<L> atPoint(const Motion<L>& m, const Point<L>& p) {
  return linear(m) + cross<L>(angular(m), p);
}

/// Velocity and acceleration of a body one joint further down: joint screw s moving at
/// (qd, qdd), v and a that of the parent body on entry.
template <int L>
void stepMotion(const Motion<L>& s, double qd, double qdd, Motion<L>& v, Motion<L>& a) {
  v += s * qd;
  a += s * qdd + cross<L>(v, s) * qd;
}

/// One joint's columns of the frame's derivatives (point quantities at the frame origin p):
/// d velocity / d q, d acceleration / d q and d acceleration / d qd.
template <int L>
struct FrameColumns {
  Motion<L> dvelocity_dq, dacceleration_dq, dacceleration_dqd;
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
template <int L>
void frameColumns(const Motion<L>& s, const Motion<L>& vl, const Motion<L>& al, const Motion<L>& v,
                  const Motion<L>& a, const Point<L>& p, const Point<L>& vp, const Point<L>& jp,
                  FrameColumns<L>& out) {
  const Point<L> w = angular(v);
  const Point<L> dw = angular(a);
  const Motion<L> beyond = v - vl;  // velocity of the body relative to joint l's child body
  const Motion<L> dV = cross<L>(s, beyond);
  const Motion<L> dA = cross<L>(s, Motion<L>(a - al - cross<L>(vl, beyond))) + cross<L>(vl, dV);
  const Motion<L> dAd = dV + cross<L>(vl, s);
  const Point<L> dvp = atPoint<L>(dV, p) + cross<L>(w, jp);
  const Point<L> dwv = angular(dV);
  out.dvelocity_dq << dvp, dwv;
  out.dacceleration_dq << atPoint<L>(dA, p) + cross<L>(dw, jp) + cross<L>(dwv, vp) +
                              cross<L>(w, dvp),
      angular(dA);
  out.dacceleration_dqd << atPoint<L>(dAd, p) + cross<L>(angular(s), vp) + cross<L>(w, jp),
      angular(dAd);
}

}  // namespace pemo::multibody::detail
