#pragma once
// 3-vectors of the dynamics recursion as 4-lane vectors (x, y, z, 0), one 256-bit register
// each: a cross product is three shuffles, a product and a fused multiply-subtract, a
// matrix-vector product three broadcasts and three fused multiply-adds. Its functions are
// compiled for AVX2 and FMA, so only code compiled for them may call them; the joint
// constants act through their padded columns (lanes). Lane 3 stays 0 because every padded
// input has a 0 there.

#include <Eigen/Core>

#include <cstring>

#include "pemo/multibody/data.hpp"

#include "kernel_avx2_begin.hpp"

namespace pemo::multibody::detail {

struct Avx2Lanes {
  typedef double V __attribute__((vector_size(32)));
  using K = Data::JointConstants;
  struct Turn {
    V cs, sn;  // (c, c, 1, 0) and (s, -s, 0, 0)
  };

  static V load(const double* p) {
    V x;
    std::memcpy(&x, p, sizeof x);
    return x;
  }
  static void store(double* p, V x) { std::memcpy(p, &x, sizeof x); }
  static V make(const Eigen::Vector3d& x) { return V{x.x(), x.y(), x.z(), 0.0}; }
  static V zero() { return V{0.0, 0.0, 0.0, 0.0}; }
  /// x + d e_z
  static V plusAxial(V x, double d) { return x + V{0.0, 0.0, d, 0.0}; }
  static double z(V x) { return x[2]; }
  static V yzx(V x) { return __builtin_shufflevector(x, x, 1, 2, 0, 3); }
  static V swapXY(V x) { return __builtin_shufflevector(x, x, 1, 0, 2, 3); }
  /// x × y = yzx(x ∘ yzx(y) − yzx(x) ∘ y)
  static V cross(V x, V y) { return yzx(x * yzx(y) - yzx(x) * y); }
  static V crossZ(V x) { return swapXY(x) * V{1.0, -1.0, 0.0, 0.0}; }
  static V mul(V x, V y) { return x * y; }
  static double sum(V x) { return (x[0] + x[1]) + x[2]; }
  static double lane(V x, int i) { return x[i]; }
  static V unit(int i) {
    V e = zero();
    e[i] = 1.0;
    return e;
  }
  /// Rows of the matrix whose columns are c: a 4 x 4 transpose with a zero fourth column.
  static void transpose(const V (&c)[3], V (&r)[3]) {
    const V o = zero();
    const V lo01 = __builtin_shufflevector(c[0], c[1], 0, 4, 2, 6);  // (x0, x1, z0, z1)
    const V hi01 = __builtin_shufflevector(c[0], c[1], 1, 5, 3, 7);  // (y0, y1, 0, 0)
    const V lo2 = __builtin_shufflevector(c[2], o, 0, 4, 2, 6);      // (x2, 0, z2, 0)
    const V hi2 = __builtin_shufflevector(c[2], o, 1, 5, 3, 7);      // (y2, 0, 0, 0)
    r[0] = __builtin_shufflevector(lo01, lo2, 0, 1, 4, 5);
    r[1] = __builtin_shufflevector(hi01, hi2, 0, 1, 4, 5);
    r[2] = __builtin_shufflevector(lo01, lo2, 2, 3, 6, 7);
  }

  static Turn turnOf(double c, double s) { return {V{c, c, 1.0, 0.0}, V{s, -s, 0.0, 0.0}}; }
  static V unturn(const Turn& t, V x) { return x * t.cs + swapXY(x) * t.sn; }
  static V turn(const Turn& t, V x) { return x * t.cs - swapXY(x) * t.sn; }

  /// Columns c times x.
  static V times(const V (&c)[3], V x) {
    return c[0] * __builtin_shufflevector(x, x, 0, 0, 0, 0) +
           c[1] * __builtin_shufflevector(x, x, 1, 1, 1, 1) +
           c[2] * __builtin_shufflevector(x, x, 2, 2, 2, 2);
  }
  /// Columns c (3 x 4, column-major, padded) times x.
  static V times(const double (&c)[3][4], V x) {
    const V cols[3] = {load(c[0]), load(c[1]), load(c[2])};
    return times(cols, x);
  }
  static V toChild(const K& k, V x) { return times(k.lanes.Ct, x); }
  static V toParent(const K& k, V x) { return times(k.lanes.C, x); }
  static V toJoint(const K& k, V x) { return times(k.lanes.A, x); }
  static V inertia(const K& k, V x) { return times(k.lanes.inertia, x); }
  static V offset(const K& k) { return load(k.lanes.offset); }
  static V mc(const K& k) { return load(k.lanes.mc); }
  static V originAxis(const K& k) { return load(k.lanes.C[2]); }
  /// (f, m) to 6 consecutive doubles.
  static void storeWrench(double* w, V f, V m) {
    for (int i = 0; i < 3; ++i) {
      w[i] = f[i];
      w[3 + i] = m[i];
    }
  }
};

}  // namespace pemo::multibody::detail

#include "kernel_avx2_end.hpp"
