// Refinement works per limit and joint: verification reports which limit of which joint is
// violated where, and the problem adds exactly those rows.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pemo/tasks/point_to_point.hpp"
#include "pemo/tasks/verification.hpp"
#include "task_fixtures.hpp"

namespace {

using pemo::tasks::GridViolation;
using pemo::tasks::LimitKind;
using pemo::tasks::PointToPointProblem;

// Two joints on 11 grid points over 1 s, everything at half its limits.
pemo::tasks::SolutionSamples quietSamples() {
  pemo::tasks::SolutionSamples s;
  s.t = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
  s.q = Eigen::MatrixXd::Zero(2, 11);
  s.qd = Eigen::MatrixXd::Constant(2, 11, 0.5);
  s.qdd = Eigen::MatrixXd::Zero(2, 11);
  s.tau = Eigen::MatrixXd::Constant(2, 11, 5.0);
  return s;
}

pemo::tasks::LimitSet unitLimits() {
  return {Eigen::Vector2d(-1, -1),
          Eigen::Vector2d(1, 1),
          Eigen::Vector2d(1, 1),
          Eigen::Vector2d(10, 10),
          {},
          {}};
}

bool has(const std::vector<GridViolation>& list, double tau, LimitKind kind, int joint) {
  return std::any_of(list.begin(), list.end(), [&](const GridViolation& v) {
    return std::abs(v.tau - tau) < 1e-12 && v.kind == kind && v.joint == joint;
  });
}

TEST(TasksRefinement, VerificationNamesTheLimitAndJointAtEachLocalPeak) {
  auto s = quietSamples();
  s.qd(1, 3) = 1.2;  // velocity of joint 1 peaks at t = 0.3
  s.qd(1, 4) = 1.1;
  s.tau(0, 7) = -10.5;  // torque of joint 0 at t = 0.7
  s.tau(0, 10) = 30.0;  // end points are fixed by the boundary map: never reported
  const auto v = pemo::tasks::verify(s, unitLimits(), 1e-6);
  EXPECT_EQ(v.violations.size(), 2u);
  EXPECT_TRUE(has(v.violations, 0.3, LimitKind::Velocity, 1));
  EXPECT_TRUE(has(v.violations, 0.7, LimitKind::Torque, 0));
  EXPECT_FALSE(has(v.violations, 0.4, LimitKind::Velocity, 1)) << "not a local peak";
  EXPECT_NEAR(v.velocity.value, 0.2, 1e-12);
  EXPECT_EQ(v.velocity.joint, 1);
}

// Torque of joint 0 as a bump of height 1.0001 τ_max at t* = 0.4637, between the points of an
// 11-point grid over 1 s; joint 1 has a bump at half its limit; joint 0's position peaks 0.002
// below its upper limit at t = 0.71, velocity stays flat at half its limit.
pemo::tasks::SolutionSamples bumpsAt(const Eigen::VectorXd& t) {
  pemo::tasks::SolutionSamples s;
  const auto n = t.size();
  s.t = t;
  s.q = Eigen::MatrixXd::Zero(2, n);
  s.qd = Eigen::MatrixXd::Constant(2, n, 0.5);
  s.qdd = Eigen::MatrixXd::Zero(2, n);
  s.tau.resize(2, n);
  for (Eigen::Index m = 0; m < n; ++m) {
    const double d = t[m] - 0.4637;
    s.tau(0, m) = 10.001 * std::exp(-d * d / (2 * 0.15 * 0.15));
    s.tau(1, m) = 5.0 * std::exp(-d * d / (2 * 0.15 * 0.15));
    s.q(0, m) = 0.998 - 0.5 * (t[m] - 0.71) * (t[m] - 0.71);
  }
  return s;
}

TEST(TasksRefinement, VerificationMaximizesNearLimitPeaksBetweenGridPoints) {
  const Eigen::VectorXd grid = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
  const auto samples = bumpsAt(grid);
  // The grid alone sees the bump at 0.5: 10.001 exp(-0.0363² / 0.045) = 9.71 N m, 2.9 % below.
  const auto sampled = pemo::tasks::verify(samples, unitLimits(), 1e-6);
  EXPECT_NEAR(sampled.torque.value, 10.001 * std::exp(-0.0363 * 0.0363 / 0.045) / 10.0 - 1.0,
              1e-12);
  EXPECT_TRUE(sampled.violations.empty());
  EXPECT_EQ(sampled.peaksSearched, 0);

  const auto searched = pemo::tasks::verify(samples, unitLimits(), 1e-6, bumpsAt);
  EXPECT_NEAR(searched.torque.value, 1e-4, 1e-10);
  EXPECT_NEAR(searched.torque.time, 0.4637, 1e-6);
  EXPECT_EQ(searched.torque.joint, 0);
  ASSERT_EQ(searched.violations.size(), 1u);
  EXPECT_NEAR(searched.violations[0].tau, 0.4637, 1e-6);
  EXPECT_EQ(searched.violations[0].kind, LimitKind::Torque);
  EXPECT_EQ(searched.violations[0].joint, 0);
  // Position peaks at 0.998 of the upper limit of 1 at t = 0.71, between grid points: a margin
  // of 0.001 of the range 2, found exactly.
  EXPECT_NEAR(searched.position.value, -0.001, 1e-10);
  EXPECT_NEAR(searched.position.time, 0.71, 1e-6);
  // Peaks far below the limit (joint 1's torque at half of it, the flat velocities, each point
  // of which is a local maximum) are not searched; joint 0's torque and position peaks are.
  EXPECT_EQ(searched.peaksSearched, 2);
}

TEST(TasksRefinement, ProblemAddsExactlyTheRequestedRows) {
  // joint_load samples torques only (velocity through the hull), 3 joints.
  auto task = pemo::test::exampleTask("humanoid_arm/joint_load.yaml");
  PointToPointProblem base(task.model, task.spec, *task.cost);
  PointToPointProblem refined(task.model, task.spec, *task.cost,
                              {{0.123, LimitKind::Torque, 2},
                               {0.123, LimitKind::Torque, 0},
                               {0.5005, LimitKind::Torque, 1},
                               {0.5005, LimitKind::Velocity, 1}});
  EXPECT_EQ(refined.numConstraints(), base.numConstraints() + 3)
      << "three torque rows; the velocity row is ignored because velocities are not sampled";
  EXPECT_EQ(refined.sampleTaus().size(), base.sampleTaus().size() + 2);
  EXPECT_TRUE(refined.constrains(0.123, LimitKind::Torque, 0));
  EXPECT_TRUE(refined.constrains(0.123, LimitKind::Torque, 2));
  EXPECT_FALSE(refined.constrains(0.123, LimitKind::Torque, 1));
  EXPECT_FALSE(refined.constrains(0.5005, LimitKind::Velocity, 1));
  EXPECT_TRUE(base.constrains(33.0 / 99.0, LimitKind::Torque, 1))
      << "uniform samples (k / 99) constrain every limit";
  EXPECT_FALSE(base.constrains(0.123, LimitKind::Torque, 0));
  EXPECT_TRUE(base.samplesLimit(LimitKind::Torque, 1));
  EXPECT_FALSE(base.samplesLimit(LimitKind::Velocity, 1)) << "joint_load bounds q̇ by its hull";
}

}  // namespace
