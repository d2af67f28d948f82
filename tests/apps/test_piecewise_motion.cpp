// The interpolants of `pemo verify`: each reproduces the polynomials of its degree exactly and
// passes through what it is given.

#include <gtest/gtest.h>

#include <cmath>

#include "piecewise_motion.hpp"

namespace {

using pemo::app::GivenTrajectory;
using pemo::app::Interpolation;
using pemo::app::PiecewiseMotion;

// p(t) = sum c_i t^i and its first three derivatives.
Eigen::Vector4d polynomial(const std::vector<double>& c, double t) {
  Eigen::Vector4d out = Eigen::Vector4d::Zero();
  for (std::size_t i = 0; i < c.size(); ++i)
    for (int k = 0; k < 4; ++k) {
      if (static_cast<int>(i) < k) continue;
      double factor = 1.0;
      for (int f = 0; f < k; ++f) factor *= static_cast<double>(static_cast<int>(i) - f);
      out[k] += c[i] * factor * std::pow(t, static_cast<double>(static_cast<int>(i) - k));
    }
  return out;
}

// Uneven times so that no interval length is special.
GivenTrajectory sampled(const std::vector<double>& c, int derivatives) {
  GivenTrajectory g;
  g.file = "test";
  g.joints = {"a"};
  g.t = (Eigen::VectorXd(5) << 0.0, 0.3, 0.45, 1.0, 1.7).finished();
  g.q.resize(1, 5);
  if (derivatives >= 1) g.qd.resize(1, 5);
  if (derivatives >= 2) g.qdd.resize(1, 5);
  for (int k = 0; k < 5; ++k) {
    const auto p = polynomial(c, g.t[k]);
    g.q(0, k) = p[0];
    if (derivatives >= 1) g.qd(0, k) = p[1];
    if (derivatives >= 2) g.qdd(0, k) = p[2];
  }
  return g;
}

void expectReproduces(const PiecewiseMotion& motion, const std::vector<double>& c, int orders) {
  Eigen::VectorXd q(1), qd(1), qdd(1), jerk(1);
  for (double t = 0.0; t <= 1.7; t += 0.01) {
    motion.evaluate(t, q, qd, qdd, jerk);
    const auto p = polynomial(c, t);
    const Eigen::Vector4d got(q[0], qd[0], qdd[0], jerk[0]);
    for (int k = 0; k < orders; ++k)
      EXPECT_NEAR(got[k], p[k], 1e-9 * (1 + std::abs(p[k]))) << t << " order " << k;
  }
}

TEST(PiecewiseMotion, QuinticHermiteIsExactForQuintics) {
  const std::vector<double> c = {0.3, -1.0, 2.0, 0.7, -1.3, 0.4};
  const PiecewiseMotion motion(sampled(c, 2));
  EXPECT_EQ(motion.method(), Interpolation::QuinticHermite);
  expectReproduces(motion, c, 4);
}

TEST(PiecewiseMotion, CubicHermiteIsExactForCubics) {
  const std::vector<double> c = {-0.2, 0.5, 1.5, -0.8};
  const PiecewiseMotion motion(sampled(c, 1));
  EXPECT_EQ(motion.method(), Interpolation::CubicHermite);
  expectReproduces(motion, c, 4);
}

TEST(PiecewiseMotion, NaturalCubicPassesThroughThePointsAndIsC2) {
  const std::vector<double> c = {0.1, 0.4, -2.0, 1.0, 0.3};
  const GivenTrajectory g = sampled(c, 0);
  const PiecewiseMotion motion(g);
  EXPECT_EQ(motion.method(), Interpolation::NaturalCubic);
  Eigen::VectorXd q(1), qd(1), qdd(1), jerk(1), left(3);
  for (int k = 0; k < 5; ++k) {
    motion.evaluate(g.t[k], q, qd, qdd, jerk);
    EXPECT_NEAR(q[0], g.q(0, k), 1e-12);
    if (k == 0 || k == 4) {
      EXPECT_NEAR(qdd[0], 0.0, 1e-9);  // natural ends
      continue;
    }
    // Position, velocity and acceleration agree from both sides of an inner point.
    motion.evaluate(g.t[k] - 1e-9, q, qd, qdd, jerk);
    left << q[0], qd[0], qdd[0];
    motion.evaluate(g.t[k], q, qd, qdd, jerk);
    EXPECT_NEAR(left[0], q[0], 1e-7);
    EXPECT_NEAR(left[1], qd[0], 1e-6);
    EXPECT_NEAR(left[2], qdd[0], 1e-6);
  }
  // A straight line is reproduced exactly.
  expectReproduces(PiecewiseMotion(sampled({0.5, -1.5}, 0)), {0.5, -1.5}, 4);
}

}  // namespace
