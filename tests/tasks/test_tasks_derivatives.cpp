#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include "pemo/tasks/point_to_point.hpp"
#include "task_fixtures.hpp"

namespace {

using pemo::tasks::LimitKind;
using pemo::tasks::PointToPointProblem;

struct Case {
  std::string problem;  ///< example problem file
  std::vector<std::string> overrides;
  std::string label;
};

// Central differences of evalValues; every entry of the exact Jacobian must match, and every
// entry outside the declared structure must be zero (the structure is complete).
void checkDerivatives(PointToPointProblem& problem, const Eigen::VectorXd& x) {
  const int n = problem.numVariables();
  const int m = problem.numConstraints();
  const auto structure = problem.jacobianStructure();
  Eigen::VectorXd grad(n), jac(static_cast<Eigen::Index>(structure.size()));
  problem.evalDerivatives(x, grad, jac);
  Eigen::MatrixXd exact = Eigen::MatrixXd::Zero(m, n);
  for (std::size_t e = 0; e < structure.size(); ++e)
    exact(structure[e].row, structure[e].col) = jac[static_cast<Eigen::Index>(e)];

  Eigen::VectorXd gradFd(n);
  Eigen::MatrixXd jacFd(m, n);
  Eigen::VectorXd cp(m), cm(m);
  for (int v = 0; v < n; ++v) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[v]));
    Eigen::VectorXd xp = x, xm = x;
    xp[v] += h;
    xm[v] -= h;
    double fp = 0, fm = 0;
    problem.evalValues(xp, fp, cp);
    problem.evalValues(xm, fm, cm);
    gradFd[v] = (fp - fm) / (2 * h);
    jacFd.col(v) = (cp - cm) / (2 * h);
  }
  const double gscale = std::max(1.0, grad.cwiseAbs().maxCoeff());
  for (int v = 0; v < n; ++v)
    EXPECT_NEAR(grad[v], gradFd[v], 1e-6 * gscale) << "gradient entry " << v;
  const double jscale = std::max(1.0, exact.cwiseAbs().maxCoeff());
  int bad = 0;
  for (int r = 0; r < m && bad < 10; ++r)
    for (int v = 0; v < n && bad < 10; ++v)
      if (std::abs(exact(r, v) - jacFd(r, v)) > 1e-6 * jscale) {
        ++bad;
        ADD_FAILURE() << "jacobian (" << r << ", " << v << "): exact " << exact(r, v) << " fd "
                      << jacFd(r, v);
      }
}

class TasksDerivatives : public ::testing::TestWithParam<Case> {};

TEST_P(TasksDerivatives, GradientAndJacobianMatchCentralDifferencesAtRandomPoints) {
  const auto& c = GetParam();
  const bool shared = c.problem.rfind("panda", 0) == 0;
  const bool testFile = c.problem.rfind("tests/", 0) == 0;
  auto task =
      shared ? pemo::test::taskFromFile(
                   std::string(PEMO_SOURCE_DIR) + "/tests/tasks/panda_problem.yaml", c.overrides)
      : testFile
          ? pemo::test::taskFromFile(std::string(PEMO_SOURCE_DIR) + "/" + c.problem, c.overrides)
          : pemo::test::exampleTask(c.problem, c.overrides);
  PointToPointProblem problem(task.model, task.spec, *task.cost,
                              {{0.123, LimitKind::Torque, 0},
                               {0.5005, LimitKind::Torque, 1},
                               {0.5005, LimitKind::Velocity, 0}});
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int trial = 0; trial < 2; ++trial) {
    Eigen::VectorXd x = problem.initialGuess();
    for (int v = 0; v < x.size(); ++v) x[v] += noise(rng);
    // t_f comes before the free via times.
    const auto freeVias = std::count_if(task.spec.viaPoints.begin(), task.spec.viaPoints.end(),
                                        [](const auto& via) { return via.freeTime; });
    if (task.spec.trajectory.finalTime.free) x[x.size() - 1 - freeVias] = 0.7 + 0.3 * trial;
    SCOPED_TRACE("trial " + std::to_string(trial));
    checkDerivatives(problem, x);
  }
}

const std::vector<std::string> kHull = {"constraints.position_hull=true",
                                        "constraints.velocity_hull=true"};

// Acceleration and jerk limits on some joints: their hodograph hull rows.
const std::vector<std::string> kHigherOrderHulls = {
    "limits.shoulder_flexion.acceleration=60", "limits.elbow.acceleration=80",
    "limits.shoulder_flexion.jerk=900", "limits.shoulder_abduction.jerk=700"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

INSTANTIATE_TEST_SUITE_P(
    PaperArm, TasksDerivatives,
    ::testing::Values(Case{"humanoid_arm/time_optimal.yaml", kHull, "time_optimal_free_tf"},
                      Case{"humanoid_arm/time_optimal.yaml",
                           {"trajectory.final_time=1.5"},
                           "time_optimal_fixed_tf"},
                      Case{"humanoid_arm/joint_load.yaml", {}, "joint_load_fixed_tf"},
                      Case{"humanoid_arm/joint_load.yaml",
                           with(kHull, {"trajectory.final_time={free: true, initial: 1.0}"}),
                           "joint_load_free_tf"},
                      Case{"humanoid_arm/vertical_torque.yaml", {}, "vertical_torque_fixed_tf"},
                      Case{"humanoid_arm/time_optimal.yaml", kHigherOrderHulls,
                           "time_optimal_free_tf_acceleration_jerk_hulls"},
                      Case{"humanoid_arm/joint_load.yaml", kHigherOrderHulls,
                           "joint_load_fixed_tf_acceleration_jerk_hulls"},
                      Case{"humanoid_arm/vertical_torque.yaml",
                           {"trajectory.final_time={free: true, initial: 1.0}",
                            "trajectory.samples=30"},
                           "vertical_torque_free_tf"}),
    [](const auto& info) { return info.param.label; });

// A goal pose frees q(t_f): the pose rows (position and orientation, or a tolerance box on a
// point) and the rest rows that keep q̇(t_f) = 0.
INSTANTIATE_TEST_SUITE_P(
    GoalPose, TasksDerivatives,
    ::testing::Values(Case{"robots/ur5_pose.yaml", {}, "ur5_pose_fixed_tf"},
                      Case{"robots/ur5_pose.yaml",
                           {"trajectory.final_time={free: true, initial: 2.0}",
                            "trajectory.zero_end_acceleration=true", "trajectory.samples=30"},
                           "ur5_pose_free_tf_zero_end_acceleration"},
                      Case{"tests/tasks/ur5_position_problem.yaml", {}, "ur5_point_box_free_tf"}),
    [](const auto& info) { return info.param.label; });

// Via points: a tool pose with orientation (curved rows at its sample) and joint values, at given
// times and at free ones (rows at q(τ) with τ's column; with a free t_f; with a free goal).
INSTANTIATE_TEST_SUITE_P(
    ViaPoints, TasksDerivatives,
    ::testing::Values(Case{"tests/tasks/ur5_via_problem.yaml", {}, "ur5_via_pose_and_joints"},
                      Case{"tests/tasks/ur5_via_problem.yaml",
                           {"trajectory.final_time={free: true, initial: 2.0}"},
                           "ur5_via_pose_and_joints_free_tf"},
                      Case{"tests/tasks/ur5_free_via_problem.yaml", {}, "ur5_free_via_times"},
                      Case{"tests/tasks/ur5_free_via_problem.yaml",
                           {"trajectory.final_time={free: true, initial: 2.0}"},
                           "ur5_free_via_times_free_tf"},
                      Case{"robots/ur5_pose.yaml",
                           {"via_points=[{link: tool0, position: [0.5, 0.52, 0.55]}]",
                            "trajectory.samples=30"},
                           "ur5_free_via_time_goal_pose"}),
    [](const auto& info) { return info.param.label; });

INSTANTIATE_TEST_SUITE_P(
    Panda, TasksDerivatives,
    ::testing::Values(
        Case{"panda", {}, "joint_load_fixed_tf"},
        Case{"panda", {"trajectory.final_time={free: true, initial: 2.0}"}, "joint_load_free_tf"},
        Case{"panda", {"cost.plugin=time_optimal", "cost.parameters={}"}, "time_optimal_fixed_tf"},
        Case{"panda",
             {"cost.plugin=vertical_torque", "cost.parameters={joint: panda_joint1}"},
             "vertical_torque_fixed_tf"},
        Case{"panda",
             {"cost.plugin=time_optimal", "cost.parameters={}",
              "trajectory.final_time={free: true, initial: 2.0}"},
             "time_optimal_free_tf"},
        Case{"panda",
             {"cost.plugin=vertical_torque", "cost.parameters={joint: panda_joint1}",
              "trajectory.final_time={free: true, initial: 2.5}"},
             "vertical_torque_free_tf"}),
    [](const auto& info) { return info.param.label; });

// A cost on link kinematics (the squared acceleration of a tool point): pemo's chain rule
// through the point's pose, velocity and acceleration, on ur5 and on the paper's arm.
INSTANTIATE_TEST_SUITE_P(
    LinkCost, TasksDerivatives,
    ::testing::Values(Case{"robots/ur5_tool_acceleration.yaml",
                           {"trajectory.samples=30"},
                           "ur5_tool_acceleration_fixed_tf"},
                      Case{"robots/ur5_tool_acceleration.yaml",
                           {"trajectory.final_time={free: true, initial: 2.0}",
                            "trajectory.samples=30"},
                           "ur5_tool_acceleration_free_tf"},
                      Case{"humanoid_arm/joint_load.yaml",
                           {"cost.plugin=tool_acceleration",
                            "cost.parameters={link: forearm, offset: [0.05, 0, -0.3]}"},
                           "arm_tool_acceleration_fixed_tf"}),
    [](const auto& info) { return info.param.label; });

// The free via times of tests/tasks/ur5_free_via_problem.yaml (two free, then one at 0.7): the
// last two variables, starting evenly spaced in (0, 0.7), bounded 0.01 inside (0, 0.7), with one
// row keeping the second 0.01 after the first; its Jacobian is exact, and one broken entry of
// τ's column is what the check above would catch.
TEST(TasksDerivativesFreeVia, TimesAreBoundedOrderedVariablesWithAnExactColumn) {
  auto task = pemo::test::taskFromFile(
      std::string(PEMO_SOURCE_DIR) + "/tests/tasks/ur5_free_via_problem.yaml", {});
  PointToPointProblem problem(task.model, task.spec, *task.cost);
  const int n = problem.numVariables();
  const Eigen::VectorXd x0 = problem.initialGuess();
  EXPECT_NEAR(x0[n - 2], 0.7 / 3, 1e-12);
  EXPECT_NEAR(x0[n - 1], 1.4 / 3, 1e-12);
  for (const int v : {n - 2, n - 1}) {
    EXPECT_DOUBLE_EQ(problem.variableLower()[v], 0.01);
    EXPECT_DOUBLE_EQ(problem.variableUpper()[v], 0.69);
  }
  const Eigen::VectorXd times = problem.viaTimes(x0);
  EXPECT_EQ(times, Eigen::Vector3d(0.7 / 3, 1.4 / 3, 0.7));

  Eigen::VectorXd x = x0;
  x[n - 2] = 0.31;  // the same span as 0.7/3 no more: the rows follow τ across spans
  x[n - 1] = 0.52;
  const auto structure = problem.jacobianStructure();
  Eigen::VectorXd grad(n), jac(static_cast<Eigen::Index>(structure.size()));
  problem.evalDerivatives(x, grad, jac);
  Eigen::VectorXd c(problem.numConstraints()), cp = c, cm = c;
  double f = 0.0;
  problem.evalValues(x, f, c);
  int order = -1;
  for (int r = 0; r < problem.numConstraints(); ++r)
    if (problem.constraintLower()[r] == 0.01 && std::isinf(problem.constraintUpper()[r])) order = r;
  ASSERT_GE(order, 0) << "the order row";
  EXPECT_NEAR(c[order], 0.52 - 0.31, 1e-15);
  // τ's columns against central differences; broken by 1 %, they differ. Beyond [0, 1] (an
  // iterate of SLSQP holding τ's bounds as rows) the rows continue smoothly, still exact.
  const double h = 1e-6;
  for (const double beyond : {0.0, 1.05}) {
    if (beyond > 0.0) {
      x[n - 1] = beyond;
      problem.evalDerivatives(x, grad, jac);
    }
    for (const int v : {n - 2, n - 1}) {
      Eigen::VectorXd xp = x, xm = x;
      xp[v] += h;
      xm[v] -= h;
      problem.evalValues(xp, f, cp);
      problem.evalValues(xm, f, cm);
      const Eigen::VectorXd fd = (cp - cm) / (2 * h);
      Eigen::VectorXd exact = Eigen::VectorXd::Zero(problem.numConstraints());
      for (std::size_t e = 0; e < structure.size(); ++e)
        if (structure[e].col == v) exact[structure[e].row] = jac[static_cast<Eigen::Index>(e)];
      ASSERT_GT(exact.cwiseAbs().maxCoeff(), 0.1) << "τ moves its rows";
      EXPECT_LE((exact - fd).cwiseAbs().maxCoeff(), 1e-6 * exact.cwiseAbs().maxCoeff());
      EXPECT_GT((1.01 * exact - fd).cwiseAbs().maxCoeff(), 1e-6 * exact.cwiseAbs().maxCoeff());
    }
  }
}

}  // namespace
