// Refinement works per limit and joint: verification reports which limit of which joint is
// violated where, and the problem adds exactly those rows.

#include <gtest/gtest.h>

#include <algorithm>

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
  return {Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 1),
          Eigen::Vector2d(10, 10), {}, {}};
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
