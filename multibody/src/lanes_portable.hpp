#pragma once
// 3-vectors of the dynamics recursion as Eigen 3-vectors, for the portable path. The joint
// constants act through FixedRotation, which applies exact signed permutations as picks.

#include <Eigen/Core>

#include "pemo/multibody/data.hpp"

namespace pemo::multibody::detail {

struct PortableLanes {
  using V = Eigen::Vector3d;
  using K = Data::JointConstants;
  struct Turn {
    double c, s;
  };

  static V load(const double* p) { return Eigen::Map<const V>(p); }
  static void store(double* p, const V& x) { Eigen::Map<V>{p} = x; }
  static V make(const Eigen::Vector3d& x) { return x; }
  static V zero() { return V::Zero(); }
  /// x + d e_z
  static V plusAxial(V x, double d) {
    x.z() += d;
    return x;
  }
  static double z(const V& x) { return x.z(); }
  static V cross(const V& x, const V& y) { return x.cross(y); }
  static V mul(const V& x, const V& y) { return x.cwiseProduct(y); }
  static double sum(const V& x) { return x.sum(); }
  static double lane(const V& x, int i) { return x[i]; }
  static V unit(int i) { return V::Unit(i); }
  /// Columns c times x.
  static V times(const V (&c)[3], const V& x) { return c[0] * x.x() + c[1] * x.y() + c[2] * x.z(); }
  /// Rows of the matrix whose columns are c.
  static void transpose(const V (&c)[3], V (&r)[3]) {
    for (int i = 0; i < 3; ++i) r[i] = V(c[0][i], c[1][i], c[2][i]);
  }
  /// x × e_z
  static V crossZ(const V& x) { return V(x.y(), -x.x(), 0.0); }

  static Turn turnOf(double c, double s) { return {c, s}; }
  /// Rz(q)^T x
  static V unturn(const Turn& t, const V& x) {
    return V(t.c * x.x() + t.s * x.y(), t.c * x.y() - t.s * x.x(), x.z());
  }
  /// Rz(q) x
  static V turn(const Turn& t, const V& x) {
    return V(t.c * x.x() - t.s * x.y(), t.s * x.x() + t.c * x.y(), x.z());
  }

  static V toChild(const K& k, const V& x) { return k.originRotation.applyTransposed(x); }
  static V toParent(const K& k, const V& x) { return k.originRotation.apply(x); }
  static V toJoint(const K& k, const V& x) { return k.axisFrame.apply(x); }
  static V inertia(const K& k, const V& x) { return k.inertiaOrigin * x; }
  static V offset(const K& k) { return k.originOffset; }
  static V mc(const K& k) { return k.mc; }
  /// C e_z: the joint axis in the parent's axis frame.
  static V originAxis(const K& k) { return k.originRotation.apply(V::UnitZ()); }
  /// (f, m) to 6 consecutive doubles.
  static void storeWrench(double* w, const V& f, const V& m) {
    store(w, f);
    store(w + 3, m);
  }
};

}  // namespace pemo::multibody::detail
