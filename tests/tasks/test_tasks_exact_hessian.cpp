// The exact Lagrangian Hessian of the point-to-point problem against central differences of the
// exact Lagrangian gradient (∇f + Jᵀλ from evalDerivatives), at random x and random λ: the
// paper's tasks with fixed and free t_f, every robot of tests/data/robots (examples/robots/),
// refinement rows, and a random tree with prismatic joints and rotors.

#include <gtest/gtest.h>

#include <random>

#include "mb_random_model.hpp"
#include "pemo/tasks/point_to_point.hpp"
#include "task_fixtures.hpp"

namespace {

using pemo::tasks::LimitKind;
using pemo::tasks::PointToPointProblem;
using pemo::test::denseHessian;
using pemo::test::differencedHessian;

/// Largest entry of |H - reference| relative to the largest of |reference|.
double relativeError(const Eigen::MatrixXd& H, const Eigen::MatrixXd& reference) {
  return (H - reference).cwiseAbs().maxCoeff() / reference.cwiseAbs().maxCoeff();
}

struct Point {
  Eigen::VectorXd x, lambda;
  double objFactor;
};

Point randomPoint(const PointToPointProblem& problem, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, 0.05);
  std::uniform_real_distribution<double> multiplier(-1.0, 1.0);
  Point p;
  p.x = problem.initialGuess();
  for (int v = 0; v < p.x.size(); ++v) p.x[v] += noise(rng);
  p.lambda.resize(problem.numConstraints());
  for (int r = 0; r < p.lambda.size(); ++r) p.lambda[r] = multiplier(rng);
  p.objFactor = 0.5 + 0.5 * multiplier(rng);
  return p;
}

constexpr double kTolerance = 1e-6;
constexpr const char* kFreeTime = "trajectory.final_time={free: true, initial: 0.9}";
const std::vector<pemo::tasks::RefinementRow> kRefinement = {{0.123, LimitKind::Torque, 0},
                                                             {0.456, LimitKind::Velocity, 1},
                                                             {0.789, LimitKind::Position, 0}};

struct Case {
  std::string file;  ///< under examples/
  std::vector<std::string> overrides;
  bool refinement;
  std::string label;
};

class TasksExactHessian : public ::testing::TestWithParam<Case> {};

TEST_P(TasksExactHessian, MatchesDifferencesOfTheExactLagrangianGradient) {
  const auto& c = GetParam();
  auto overrides = c.overrides;
  overrides.push_back("solver.hessian=exact");
  auto task = pemo::test::exampleTask(c.file, overrides);
  PointToPointProblem problem(
      task.model, task.spec, *task.cost,
      c.refinement ? kRefinement : std::vector<pemo::tasks::RefinementRow>{});
  ASSERT_TRUE(problem.hasHessian());
  std::mt19937 rng(7);
  const Point p = randomPoint(problem, rng);
  const Eigen::MatrixXd H = denseHessian(problem, p.x, p.objFactor, p.lambda);
  const Eigen::MatrixXd fd = differencedHessian(problem, p.x, p.objFactor, p.lambda);
  EXPECT_LE(relativeError(H, fd), kTolerance) << c.label;
  // The cost's part alone (λ = 0): the rows must not hide an error in it.
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(problem.numConstraints());
  const Eigen::MatrixXd Hf = denseHessian(problem, p.x, 1.0, none);
  const Eigen::MatrixXd fdf = differencedHessian(problem, p.x, 1.0, none);
  // time_optimal's cost t_f is linear: its part is zero, compared on the Lagrangian's scale.
  const double scale = std::max(fdf.cwiseAbs().maxCoeff(), 1e-6 * fd.cwiseAbs().maxCoeff());
  EXPECT_LE((Hf - fdf).cwiseAbs().maxCoeff(), kTolerance * scale) << c.label;
}

std::vector<Case> cases() {
  std::vector<Case> all;
  for (const std::string task : {"time_optimal", "joint_load", "vertical_torque"}) {
    const std::string file = "humanoid_arm/" + task + ".yaml";
    all.push_back({file, {}, false, task});
    all.push_back({file, {kFreeTime}, false, task + "_free"});
    all.push_back({file,
                   {kFreeTime, "constraints.velocity_hull=true", "constraints.velocity=true"},
                   true,
                   task + "_free_refined_hull"});
    all.push_back({file, {"trajectory.final_time=1.5"}, true, task + "_fixed_refined"});
  }
  // The acceleration and jerk hulls: curved in t_f like the velocity hull.
  all.push_back({"humanoid_arm/time_optimal.yaml",
                 {"limits.shoulder_flexion.acceleration=60", "limits.elbow.jerk=900",
                  "limits.shoulder_abduction.jerk=700"},
                 false,
                 "time_optimal_acceleration_jerk_hulls"});
  // A cost without second derivatives of its own: pemo differentiates its gradient.
  const std::string v1 = std::string("cost.plugin=") + PEMO_TEST_V1_PLUGIN;
  all.push_back({"humanoid_arm/joint_load.yaml", {v1}, false, "v1_cost"});
  all.push_back({"humanoid_arm/joint_load.yaml", {v1, kFreeTime}, true, "v1_cost_free_refined"});
  // Link kinematics in the cost: the plugin's Hessian in them (the example's hand-written one,
  // the automatic one) or its gradient differenced, plus the kinematics' own curvature.
  const std::string tool = "robots/ur5_tool_acceleration.yaml";
  const std::string autodiff = std::string("cost.plugin=") + PEMO_TEST_TOOL_AUTODIFF_PLUGIN;
  all.push_back({tool, {"trajectory.samples=30"}, false, "ur5_tool_acceleration"});
  all.push_back(
      {tool, {kFreeTime, "trajectory.samples=30"}, true, "ur5_tool_acceleration_free_refined"});
  all.push_back({tool, {autodiff, "trajectory.samples=30"}, false, "ur5_tool_autodiff"});
  all.push_back({tool,
                 {autodiff, "cost.parameters.hessian=false", kFreeTime, "trajectory.samples=30"},
                 true,
                 "ur5_tool_without_plugin_hessian_free_refined"});
  for (const std::string robot : {"ur5", "panda", "talos_arm", "romeo_arm"}) {
    all.push_back({"robots/" + robot + "_time_optimal.yaml", {}, false, robot + "_time_optimal"});
    all.push_back({"robots/" + robot + "_joint_load.yaml", {}, false, robot + "_joint_load"});
    all.push_back({"robots/" + robot + "_joint_load.yaml",
                   {kFreeTime},
                   true,
                   robot + "_joint_load_free_refined"});
  }
  return all;
}

INSTANTIATE_TEST_SUITE_P(Problems, TasksExactHessian, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return info.param.label; });

// The pose rows (of the goal, or of a via point) alone carry curvature when the cost is t_f, t_f is
// fixed and no torque rows are kept, so their second derivatives cannot hide behind the dynamics'.
TEST(TasksExactHessianGoalPose, PoseRowsMatchDifferences) {
  for (const std::string file :
       {"examples/robots/ur5_pose.yaml", "tests/tasks/ur5_position_problem.yaml",
        "tests/tasks/ur5_via_problem.yaml", "tests/tasks/ur5_free_via_problem.yaml"}) {
    for (const bool alone : {true, false}) {
      std::vector<std::string> overrides{"solver.hessian=exact"};
      if (alone)
        overrides.insert(overrides.end(), {"cost.plugin=time_optimal", "cost.parameters={}",
                                           "constraints.torque=false", "trajectory.final_time=2"});
      auto task = pemo::test::taskFromFile(std::string(PEMO_SOURCE_DIR) + "/" + file, overrides);
      PointToPointProblem problem(task.model, task.spec, *task.cost, kRefinement);
      std::mt19937 rng(23);
      const Point p = randomPoint(problem, rng);
      const Eigen::MatrixXd H = denseHessian(problem, p.x, p.objFactor, p.lambda);
      const Eigen::MatrixXd fd = differencedHessian(problem, p.x, p.objFactor, p.lambda);
      if (alone) {
        EXPECT_GT(fd.cwiseAbs().maxCoeff(), 1e-3) << "the pose rows must be curved";
      }
      EXPECT_LE(relativeError(H, fd), kTolerance) << file << (alone ? " alone" : "");
    }
  }
}

// Free via times (a pose and a joint value) with a free t_f, refined: the τ–τ and τ–control
// point blocks are exact, and each of them broken by 1 % is caught.
TEST(TasksExactHessianFreeVia, TimeBlocksMatchDifferencesAndABrokenOneFails) {
  auto task = pemo::test::taskFromFile(
      std::string(PEMO_SOURCE_DIR) + "/tests/tasks/ur5_free_via_problem.yaml",
      {"solver.hessian=exact", "cost.plugin=time_optimal", "cost.parameters={}",
       "trajectory.final_time={free: true, initial: 2.0}"});
  PointToPointProblem problem(task.model, task.spec, *task.cost, kRefinement);
  std::mt19937 rng(31);
  const Point p = randomPoint(problem, rng);
  const Eigen::MatrixXd H = denseHessian(problem, p.x, p.objFactor, p.lambda);
  const Eigen::MatrixXd fd = differencedHessian(problem, p.x, p.objFactor, p.lambda);
  ASSERT_LE(relativeError(H, fd), kTolerance);
  const int n = problem.numVariables();
  for (const int v : {n - 2, n - 1}) {  // the free via times
    SCOPED_TRACE("variable " + std::to_string(v));
    ASSERT_GT(std::abs(fd(v, v)), 1e-3 * fd.cwiseAbs().maxCoeff()) << "τ–τ is curved";
    ASSERT_GT(fd.row(v).head(n - 3).cwiseAbs().maxCoeff(), 1e-3 * fd.cwiseAbs().maxCoeff());
    Eigen::MatrixXd broken = H;
    broken(v, v) *= 1.01;
    EXPECT_GT(relativeError(broken, fd), kTolerance) << "τ–τ";
    broken = H;
    broken.row(v).head(n - 3) *= 1.01;
    broken.col(v).head(n - 3) *= 1.01;
    EXPECT_GT(relativeError(broken, fd), kTolerance) << "τ–control points";
  }
}

// The same problem on a random tree (prismatic joints, rotors) in place of the paper's arm:
// the spec's limits and the cost's wrench joint (model index) fit any 3-joint model.
TEST(TasksExactHessianRandomTree, MatchesDifferencesOfTheExactLagrangianGradient) {
  for (const char* file : {"humanoid_arm/joint_load.yaml", "humanoid_arm/vertical_torque.yaml"}) {
    auto task = pemo::test::exampleTask(file, {"solver.hessian=exact", kFreeTime});
    std::mt19937 rng(19);
    for (int trial = 0; trial < 3; ++trial) {
      pemo::multibody::test::RandomTreeOptions options;
      options.joints = 3;
      const auto model = pemo::multibody::test::randomModel(rng, options);
      PointToPointProblem problem(model, task.spec, *task.cost, kRefinement);
      const Point p = randomPoint(problem, rng);
      const Eigen::MatrixXd H = denseHessian(problem, p.x, p.objFactor, p.lambda);
      const Eigen::MatrixXd fd = differencedHessian(problem, p.x, p.objFactor, p.lambda);
      EXPECT_LE(relativeError(H, fd), kTolerance) << file << " trial " << trial;
    }
  }
}

// The Hessian reads the derivative pass the problem keeps from its last Jacobian (τ's and the
// cost's wrenches' derivatives): after a Jacobian at another point, or a values pass that
// overwrote the samples, it must still be the Hessian at its own x.
TEST(TasksExactHessianCache, FollowsXAcrossJacobianAndValueCalls) {
  for (const char* file : {"humanoid_arm/joint_load.yaml", "humanoid_arm/vertical_torque.yaml",
                           "humanoid_arm/time_optimal.yaml"}) {
    auto task = pemo::test::exampleTask(file, {"solver.hessian=exact", kFreeTime});
    PointToPointProblem problem(task.model, task.spec, *task.cost, kRefinement);
    PointToPointProblem fresh(task.model, task.spec, *task.cost, kRefinement);
    std::mt19937 rng(29);
    const Point a = randomPoint(problem, rng);
    const Point b = randomPoint(problem, rng);
    const Eigen::MatrixXd Ha = denseHessian(fresh, a.x, a.objFactor, a.lambda);
    const Eigen::MatrixXd Hb = denseHessian(fresh, b.x, a.objFactor, a.lambda);
    ASSERT_GT((Ha - Hb).cwiseAbs().maxCoeff(), 1e-3 * Ha.cwiseAbs().maxCoeff()) << file;
    Eigen::VectorXd grad(problem.numVariables());
    Eigen::VectorXd jac(static_cast<Eigen::Index>(problem.jacobianStructure().size()));
    Eigen::VectorXd c(problem.numConstraints());
    double f = 0.0;
    problem.evalDerivatives(a.x, grad, jac);
    EXPECT_LE(relativeError(denseHessian(problem, b.x, a.objFactor, a.lambda), Hb), 1e-14)
        << file << ": Jacobian at a, Hessian at b";
    problem.evalDerivatives(a.x, grad, jac);
    problem.evalValues(b.x, f, c);
    EXPECT_LE(relativeError(denseHessian(problem, a.x, a.objFactor, a.lambda), Ha), 1e-14)
        << file << ": Jacobian at a, values at b, Hessian at a";
    problem.evalDerivatives(a.x, grad, jac);
    problem.evalValues(b.x, f, c);
    EXPECT_LE(relativeError(denseHessian(problem, b.x, a.objFactor, a.lambda), Hb), 1e-14)
        << file << ": Jacobian at a, values at b, Hessian at b";
  }
}

// The check can fail: one term of the Hessian off by 1 % (the cost's part, or the torque rows'
// part) is caught at this tolerance.
TEST(TasksExactHessianCheck, OneBrokenTermFails) {
  auto task =
      pemo::test::exampleTask("humanoid_arm/joint_load.yaml", {"solver.hessian=exact", kFreeTime});
  PointToPointProblem problem(task.model, task.spec, *task.cost);
  std::mt19937 rng(23);
  const Point p = randomPoint(problem, rng);
  const Eigen::MatrixXd fd = differencedHessian(problem, p.x, p.objFactor, p.lambda);
  const Eigen::MatrixXd H = denseHessian(problem, p.x, p.objFactor, p.lambda);
  ASSERT_LE(relativeError(H, fd), kTolerance);
  const Eigen::MatrixXd rows = denseHessian(problem, p.x, 0.0, p.lambda);
  const Eigen::MatrixXd costPart = H - rows;
  EXPECT_GT(relativeError(rows + 1.01 * costPart, fd), kTolerance);
  EXPECT_GT(relativeError(1.01 * rows + costPart, fd), kTolerance);
}

}  // namespace
