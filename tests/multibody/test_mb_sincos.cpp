// The inlined sin/cos of the recursions against libm, including quadrant edges, negative and
// large arguments (which must fall back to libm) and non-finite ones.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "sincos.hpp"

namespace {

using pemo::multibody::detail::sinCos;

void expectClose(double x) {
  double s = 0, c = 0;
  sinCos(x, &s, &c);
  EXPECT_NEAR(s, std::sin(x), 4e-16) << "x = " << x;
  EXPECT_NEAR(c, std::cos(x), 4e-16) << "x = " << x;
}

TEST(MultibodySinCos, MatchesLibmOnJointRanges) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> small(-10.0, 10.0), wide(-1e5, 1e5);
  for (int i = 0; i < 20000; ++i) expectClose(small(rng));
  for (int i = 0; i < 2000; ++i) expectClose(wide(rng));
}

TEST(MultibodySinCos, QuadrantEdges) {
  for (int k = -12; k <= 12; ++k) {
    const double edge = k * M_PI / 4;
    for (double x : {edge, std::nextafter(edge, -1e9), std::nextafter(edge, 1e9)}) expectClose(x);
  }
  expectClose(0.0);
  expectClose(-0.0);
  expectClose(1e-300);
}

TEST(MultibodySinCos, OutsideTheReducedRangeFallsBack) {
  expectClose(1e5);
  expectClose(-3e7);
  double s = 0, c = 0;
  sinCos(std::numeric_limits<double>::quiet_NaN(), &s, &c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
  sinCos(std::numeric_limits<double>::infinity(), &s, &c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

}  // namespace
