#pragma once
// sin and cos of a joint angle, inlined. The libm call was about a fifth of an inverse-dynamics
// call; joint angles are small, so a short Cody-Waite reduction and two Taylor polynomials do
// the same to within about one ulp. Large or non-finite arguments go to libm.

#include <cmath>

namespace pemo::multibody::detail {

inline void sinCos(double x, double* s, double* c) {
  if (!(std::abs(x) < 1e5)) {
    ::sincos(x, s, c);
    return;
  }
  // x = k pi/2 + t with |t| <= pi/4. pi/2 = P1 + P2 + P3, P1 and P2 with 33 significant bits,
  // so k P1 and k P2 are exact for |k| < 2^20 and t keeps full precision.
  constexpr double twoOverPi = 0.6366197723675814;
  constexpr double p1 = 0x1.921fb544p+0, p2 = 0x1.0b4611a6p-34, p3 = 0x1.3198a2e037073p-69;
  constexpr double roundMagic = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to integer
  const double kf = (x * twoOverPi + roundMagic) - roundMagic;
  const double t = ((x - kf * p1) - kf * p2) - kf * p3;
  const double t2 = t * t;
  // Taylor series to t^15 and t^16: the first omitted terms are below 7e-17 for |t| <= pi/4.
  constexpr double f3 = 1.0 / 6, f5 = f3 / 20, f7 = f5 / 42, f9 = f7 / 72, f11 = f9 / 110,
                   f13 = f11 / 156, f15 = f13 / 210;
  constexpr double f2 = 0.5, f4 = f2 / 12, f6 = f4 / 30, f8 = f6 / 56, f10 = f8 / 90,
                   f12 = f10 / 132, f14 = f12 / 182, f16 = f14 / 240;
  const double sp =
      t + t * t2 * (-f3 + t2 * (f5 + t2 * (-f7 + t2 * (f9 + t2 * (-f11 + t2 * (f13 - t2 * f15))))));
  const double cp =
      1.0 +
      t2 * (-f2 +
            t2 * (f4 + t2 * (-f6 + t2 * (f8 + t2 * (-f10 + t2 * (f12 + t2 * (-f14 + t2 * f16)))))));
  const int k = static_cast<int>(kf) & 3;
  // Quadrant k: (sin, cos) = (sp, cp), (cp, -sp), (-sp, -cp), (-cp, sp).
  const double sa = (k & 1) ? cp : sp;
  const double ca = (k & 1) ? sp : cp;
  *s = (k & 2) ? -sa : sa;
  *c = ((k + 1) & 2) ? -ca : ca;
}

}  // namespace pemo::multibody::detail
