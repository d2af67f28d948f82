#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "pemo/tasks/point_to_point.hpp"
#include "pemo/tasks/task.hpp"
#include "task_fixtures.hpp"

namespace fs = std::filesystem;

namespace {

using pemo::tasks::PointToPointProblem;

double objectiveAt(PointToPointProblem& problem, const Eigen::VectorXd& x) {
  double f = 0.0;
  Eigen::VectorXd c(problem.numConstraints());
  problem.evalValues(x, f, c);
  return f / problem.objectiveScale();
}

// Time optimal: J = t_f whatever the motion (eq. 7), so dJ/dt_f = 1 and dJ/dd = 0.
TEST(TasksCosts, TimeOptimalIsTheFinalTime) {
  auto task = pemo::test::exampleTask("humanoid_arm/time_optimal.yaml");
  PointToPointProblem problem(task.model, task.spec, *task.cost);
  Eigen::VectorXd x = problem.initialGuess();
  x[x.size() - 1] = 0.8;
  EXPECT_NEAR(objectiveAt(problem, x), 0.8, 1e-12);
  Eigen::VectorXd grad(x.size());
  Eigen::VectorXd jac(static_cast<Eigen::Index>(problem.jacobianStructure().size()));
  problem.evalDerivatives(x, grad, jac);
  grad /= problem.objectiveScale();
  EXPECT_NEAR(grad[x.size() - 1], 1.0, 1e-12);
  EXPECT_NEAR(grad.head(x.size() - 1).cwiseAbs().maxCoeff(), 0.0, 1e-12);
}

// Joint load with the arm hanging still at q = 0 (start = goal): the torso carries the weight
// of the 6 kg arm, f = (0, 0, m g), and the moment of the arm's centres of mass about the
// shoulder axis, m_x = g * sum(m_i * y_i) with y = 0.05 m (shoulder), 0.08 m (upper arm,
// forearm); tau_1 = axis . m = 0. J = t_f * (|f|^2 + |m|^2) (eq. 16, unit weights).
TEST(TasksCosts, JointLoadOfTheHangingArmMatchesStatics) {
  auto task =
      pemo::test::exampleTask("humanoid_arm/joint_load.yaml",
                              {"start=[0, 0, 0]", "goal=[0, 0, 0]", "trajectory.final_time=2.0"});
  PointToPointProblem problem(task.model, task.spec, *task.cost);
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(problem.numVariables());
  const double g = 9.81;
  const double fz = 6.0 * g;
  const double mx = g * (1.5 * 0.05 + 2.5 * 0.08 + 2.0 * 0.08);
  EXPECT_NEAR(objectiveAt(problem, x), 2.0 * (fz * fz + mx * mx), 1e-9 * fz * fz);
}

// Vertical torque of one link turning about a vertical axis: the torque about z that the base
// must supply is I_zz q̈ with I_zz = izz + m r^2 (gravity is parallel to the axis), so
// J = -t_f sum_k w_k (I_zz q̈_k)^2 with trapezoid weights on the uniform samples (eq. 17).
TEST(TasksCosts, VerticalTorqueOfATurntableMatchesItsInertiaTimesAcceleration) {
  const fs::path dir = fs::temp_directory_path() / "pemo_tasks_turntable";
  fs::create_directories(dir);
  std::ofstream(dir / "turntable.urdf") << R"(<robot name="turntable">
  <link name="base"/>
  <link name="arm"><inertial><origin xyz="0.3 0 0"/><mass value="2"/>
    <inertia ixx="0.01" iyy="0.01" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="yaw" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="100" velocity="10"/></joint>
</robot>)";
  std::ofstream(dir / "problem.yaml") << R"(model: {urdf: turntable.urdf}
trajectory: {samples: 41, final_time: 1.5}
start: {yaw: -1}
goal: {yaw: 1}
cost: {plugin: vertical_torque}
)";
  pemo::tasks::PluginSearchPaths paths;
  paths.useEnvironment = false;
  auto task = pemo::tasks::loadTask((dir / "problem.yaml").string(), {}, paths);
  PointToPointProblem problem(task.model, task.spec, *task.cost);
  const Eigen::VectorXd x = problem.initialGuess();
  const auto trajectory = problem.trajectory(x);
  const double inertia = 0.02 + 2.0 * 0.3 * 0.3;
  const int K = 41;
  double expected = 0.0;
  for (int k = 0; k < K; ++k) {
    const double w = (k == 0 || k == K - 1 ? 0.5 : 1.0) / (K - 1);
    const double qdd = trajectory.acceleration(1.5 * k / (K - 1))[0];
    expected -= 1.5 * w * (inertia * qdd) * (inertia * qdd);
  }
  ASSERT_LT(expected, -1e-3);
  EXPECT_NEAR(objectiveAt(problem, x), expected, 1e-9 * std::abs(expected));
}

}  // namespace
