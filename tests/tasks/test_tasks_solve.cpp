#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "pemo/tasks/task.hpp"
#include "task_fixtures.hpp"

namespace {

struct Case {
  std::string problem;
  std::string backend;
};

class TasksSolve : public ::testing::TestWithParam<Case> {};

// Every example problem must solve with every backend, and the dense-grid check (not the
// backend's word) must show all limits hold.
TEST_P(TasksSolve, ExampleSolvesAndSatisfiesLimitsOnTheDenseGrid) {
  const auto& c = GetParam();
  auto task = pemo::test::exampleTask("humanoid_arm/" + c.problem + ".yaml",
                                      {"solver.backend=" + c.backend});
  std::ostringstream sink;
  pemo::Log log(pemo::Verbosity::Quiet, sink);
  const auto result = pemo::tasks::solveTask(task, task.spec.solverOptions, log);
  EXPECT_TRUE(result.solve.success())
      << pemo::solvers::toString(result.solve.status) << ": " << result.solve.message << " / "
      << result.solve.backendMessage;
  EXPECT_LE(result.verification.worst(), 1e-6)
      << "position " << result.verification.position.value << " velocity "
      << result.verification.velocity.value << " torque " << result.verification.torque.value;
  EXPECT_GE(result.verification.gridPoints, 10 * (task.spec.trajectory.samples - 1) + 1);
  // Boundary conditions (8)-(11) hold exactly through the spline map.
  const auto& traj = result.trajectory;
  const double tf = traj.finalTime();
  EXPECT_LT((traj.position(0.0) - task.spec.start).norm(), 1e-12);
  EXPECT_LT((traj.position(tf) - task.spec.goal).norm(), 1e-12);
  EXPECT_LT(traj.velocity(0.0).norm(), 1e-9);
  EXPECT_LT(traj.velocity(tf).norm(), 1e-9);
  RecordProperty("iterations", result.iterations);
  RecordProperty("solve_time_ms", static_cast<int>(1000 * result.solveTime));
}

INSTANTIATE_TEST_SUITE_P(
    Examples, TasksSolve,
    ::testing::Values(Case{"time_optimal", "slsqp"}, Case{"joint_load", "slsqp"},
                      Case{"vertical_torque", "slsqp"}, Case{"time_optimal", "ipopt"},
                      Case{"joint_load", "ipopt"}, Case{"vertical_torque", "ipopt"}),
    [](const auto& info) { return info.param.problem + "_" + info.param.backend; });

// Ipopt with pemo's partitioned SR1 Hessian (free t_f with active torque limits; a smooth cost;
// a non-convex one) must reach a verified solution, and on joint_load the optimum SLSQP finds.
TEST(TasksSolvePartitionedSr1, IpoptSolvesEveryExampleAndAgreesWithSlsqpOnJointLoad) {
  std::ostringstream sink;
  pemo::Log log(pemo::Verbosity::Quiet, sink);
  double jointLoad = 0.0;
  for (const char* problem : {"time_optimal", "joint_load", "vertical_torque"}) {
    SCOPED_TRACE(problem);
    auto task = pemo::test::exampleTask(std::string("humanoid_arm/") + problem + ".yaml",
                                        {"solver.backend=ipopt", "solver.hessian=partitioned_sr1"});
    const auto result = pemo::tasks::solveTask(task, task.spec.solverOptions, log);
    EXPECT_TRUE(result.solve.success()) << pemo::solvers::toString(result.solve.status);
    EXPECT_LE(result.verification.worst(), 1e-6);
    if (std::string(problem) == "joint_load") jointLoad = result.cost;
  }
  auto task = pemo::test::exampleTask("humanoid_arm/joint_load.yaml", {"solver.backend=slsqp"});
  const auto reference = pemo::tasks::solveTask(task, task.spec.solverOptions, log);
  ASSERT_TRUE(reference.solve.success());
  EXPECT_NEAR(jointLoad, reference.cost, 1e-5 * std::abs(reference.cost));
}

// SLSQP's row screening (docs/solvers.md) may change the path, but not the answer, on the two
// problems with one optimum: the same cost with screening as when every row is carried.
TEST(TasksSolveRowScreening, SlsqpFindsTheSameOptimaWithAndWithoutScreening) {
  std::ostringstream sink;
  pemo::Log log(pemo::Verbosity::Quiet, sink);
  for (const char* problem : {"time_optimal", "joint_load"}) {
    SCOPED_TRACE(problem);
    double cost[2] = {0.0, 0.0};
    for (int screened = 0; screened < 2; ++screened) {
      auto task = pemo::test::exampleTask(
          std::string("humanoid_arm/") + problem + ".yaml",
          {"solver.backend=slsqp",
           std::string("solver.options.nlopt.screen_margin=") + (screened ? "0.5" : "0")});
      const auto result = pemo::tasks::solveTask(task, task.spec.solverOptions, log);
      ASSERT_TRUE(result.solve.success()) << pemo::solvers::toString(result.solve.status);
      EXPECT_LE(result.verification.worst(), 1e-6);
      cost[screened] = result.cost;
    }
    EXPECT_NEAR(cost[1], cost[0], 1e-7 * std::abs(cost[0]));
  }
}

}  // namespace
