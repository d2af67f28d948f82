// Refinement works per limit and joint: verification reports which limit of which joint is
// violated where, and the problem adds exactly those rows.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "pemo/tasks/point_to_point.hpp"
#include "pemo/tasks/task_links.hpp"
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
// Two joints at the times t, q = 0, q̇ and τ at half their limits, q̈ = q⃛ = 0.
pemo::tasks::SolutionSamples flatSamples(const Eigen::VectorXd& t) {
  pemo::tasks::SolutionSamples s;
  const auto n = t.size();
  s.t = t;
  s.q = Eigen::MatrixXd::Zero(2, n);
  s.qd = Eigen::MatrixXd::Constant(2, n, 0.5);
  s.qdd = Eigen::MatrixXd::Zero(2, n);
  s.tau = Eigen::MatrixXd::Constant(2, n, 5.0);
  s.jerk = Eigen::MatrixXd::Zero(2, n);
  return s;
}

double gaussian(double t, double centre, double width) {
  const double d = t - centre;
  return std::exp(-d * d / (2 * width * width));
}

pemo::tasks::SolutionSamples bumpsAt(const Eigen::VectorXd& t) {
  pemo::tasks::SolutionSamples s = flatSamples(t);
  for (Eigen::Index m = 0; m < t.size(); ++m) {
    s.tau(0, m) = 10.001 * gaussian(t[m], 0.4637, 0.15);
    s.tau(1, m) = 5.0 * gaussian(t[m], 0.4637, 0.15);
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

// Joint 0's acceleration as a bump of height 1.0001 q̈_max at t* = 0.4637 and joint 1's jerk as
// one of 1.0001 q⃛_max at t* = 0.2719, both between the points of an 11-point grid over 1 s;
// everything else at half its limits.
pemo::tasks::SolutionSamples hodographBumpsAt(const Eigen::VectorXd& t) {
  pemo::tasks::SolutionSamples s = flatSamples(t);
  for (Eigen::Index m = 0; m < t.size(); ++m) {
    s.qdd(0, m) = -10.001 * gaussian(t[m], 0.4637, 0.15);
    s.jerk(1, m) = 100.01 * gaussian(t[m], 0.2719, 0.1);
  }
  return s;
}

TEST(TasksRefinement, VerificationMaximizesAccelerationAndJerkPeaksBetweenGridPoints) {
  auto limits = unitLimits();
  const double inf = std::numeric_limits<double>::infinity();
  limits.acceleration = Eigen::Vector2d(10.0, inf);
  limits.jerk = Eigen::Vector2d(inf, 100.0);
  const Eigen::VectorXd grid = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
  const auto samples = hodographBumpsAt(grid);
  // The grid sees the acceleration at 0.5 (0.0363 from its peak) and the jerk at 0.3 (0.0281).
  const auto sampled = pemo::tasks::verify(samples, limits, 1e-6);
  EXPECT_NEAR(sampled.acceleration.value, 1.0001 * std::exp(-0.0363 * 0.0363 / 0.045) - 1.0, 1e-12);
  EXPECT_NEAR(sampled.jerk.value, 1.0001 * std::exp(-0.0281 * 0.0281 / 0.02) - 1.0, 1e-12);
  EXPECT_TRUE(sampled.violations.empty());

  const auto searched = pemo::tasks::verify(samples, limits, 1e-6, hodographBumpsAt);
  EXPECT_NEAR(searched.acceleration.value, 1e-4, 1e-10);
  EXPECT_NEAR(searched.acceleration.time, 0.4637, 1e-6);
  EXPECT_EQ(searched.acceleration.joint, 0);
  EXPECT_NEAR(searched.jerk.value, 1e-4, 1e-10);
  EXPECT_NEAR(searched.jerk.time, 0.2719, 1e-6);
  EXPECT_EQ(searched.jerk.joint, 1);
  EXPECT_NEAR(searched.worst(), 1e-4, 1e-10);
  EXPECT_EQ(searched.peaksSearched, 2) << "only the two near-limit peaks";
  ASSERT_EQ(searched.violations.size(), 2u);
  EXPECT_TRUE(std::any_of(
      searched.violations.begin(), searched.violations.end(), [](const GridViolation& v) {
        return v.kind == LimitKind::Acceleration && v.joint == 0 && std::abs(v.tau - 0.4637) < 1e-6;
      }));
  EXPECT_TRUE(std::any_of(
      searched.violations.begin(), searched.violations.end(), [](const GridViolation& v) {
        return v.kind == LimitKind::Jerk && v.joint == 1 && std::abs(v.tau - 0.2719) < 1e-6;
      }));
  // Without third derivatives in the samples the jerk limits cannot be checked, and are not.
  auto noJerk = samples;
  noJerk.jerk.resize(0, 0);
  EXPECT_EQ(pemo::tasks::verify(noJerk, limits, 1e-6).jerk.joint, -1);
}

// The ur5 example's tool tip along its initial guess, under a ceiling (a box's upper z) 0.1 mm
// below its highest point: a grid whose points miss that point sees less, the search between
// them finds it as a grid 2000 times finer does.
TEST(TasksRefinement, VerificationMaximizesWorkspacePeaksBetweenGridPoints) {
  auto task = pemo::test::exampleTask("robots/ur5_pose.yaml");
  const PointToPointProblem problem(task.model, task.spec, *task.cost);
  const auto guess = problem.trajectory(problem.initialGuess());
  const double tf = guess.finalTime();
  const auto& model = task.model;
  pemo::tasks::TaskSpec spec = task.spec;
  pemo::tasks::WorkspaceBound ceiling = spec.workspace.at(0);
  spec.hasGoalPose = false;  // so that the bound's point is the task's first link
  spec.viaPoints.clear();

  const int fine = 40001;
  const auto fineSamples = pemo::tasks::sampleSolution(model, guess, fine);
  const Eigen::Matrix3Xd path =
      pemo::tasks::linkPositions(model, pemo::tasks::taskLinks(model, spec).at(0), fineSamples.q);
  Eigen::Index top = 0;
  const double highest = path.row(2).maxCoeff(&top);
  const double tTop = fineSamples.t[top];
  ASSERT_GT(tTop, 0.1 * tf);
  ASSERT_LT(tTop, 0.9 * tf) << "the highest point is interior";
  ceiling.box = true;
  const double inf = std::numeric_limits<double>::infinity();
  ceiling.lower = Eigen::Vector3d::Constant(-inf);
  ceiling.upper = Eigen::Vector3d(inf, inf, highest - 1e-4);
  spec.workspace = {ceiling};

  // The coarsest grid of at least 11 points whose nearest point lies 0.3 steps or more from t*.
  int M = 11;
  while (std::abs(std::fmod(tTop / tf * (M - 1), 1.0) - 0.5) > 0.2) ++M;
  const auto samples = pemo::tasks::sampleSolution(model, guess, M);
  const pemo::tasks::MotionAt at = [&](const Eigen::VectorXd& t) {
    return pemo::tasks::sampleSolutionAt(model, guess, t);
  };
  pemo::tasks::Verification sampled, searched;
  pemo::tasks::verifyWorkspace(model, spec, samples, 1e-6, sampled);
  pemo::tasks::verifyWorkspace(model, spec, samples, 1e-6, searched, at);
  EXPECT_LT(sampled.workspace.value, 1e-4 - 1e-6) << "the grid misses the top";
  EXPECT_EQ(sampled.peaksSearched, 0);
  EXPECT_NEAR(searched.workspace.value, 1e-4, 1e-8);
  EXPECT_NEAR(searched.workspace.time, tTop, 2 * tf / (fine - 1));
  EXPECT_EQ(searched.workspace.joint, 0);
  EXPECT_GE(searched.peaksSearched, 1);
  ASSERT_EQ(searched.violations.size(), 1u);
  EXPECT_EQ(searched.violations[0].kind, LimitKind::Workspace);
  EXPECT_NEAR(searched.violations[0].tau, tTop / tf, 2.0 / (fine - 1));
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
