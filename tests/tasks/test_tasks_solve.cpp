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
  // Solved means certified, on the last round's problem.
  EXPECT_TRUE(result.solve.optimality.certified) << result.solve.optimality.describe();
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

// Stopped early on time_optimal (a loose tolerance), each backend ends at a feasible point
// whose final time could still shrink: no torque limit is active there, so no multipliers can
// balance ∂f/∂t_f. pemo reports it as not optimal, never as solved.
TEST(TasksSolveOptimality, AnEarlyStopOnTimeOptimalIsNotOptimal) {
  std::ostringstream sink;
  pemo::Log log(pemo::Verbosity::Quiet, sink);
  auto optimal =
      pemo::test::exampleTask("humanoid_arm/time_optimal.yaml", {"solver.backend=ipopt"});
  const auto best = pemo::tasks::solveTask(optimal, optimal.spec.solverOptions, log);
  ASSERT_TRUE(best.success(optimal.spec.verify.tolerance)) << best.solve.message;
  const double reference = best.trajectory.finalTime();
  for (const char* backend : {"slsqp", "ipopt"}) {
    SCOPED_TRACE(backend);
    auto task =
        pemo::test::exampleTask("humanoid_arm/time_optimal.yaml",
                                {std::string("solver.backend=") + backend,
                                 "solver.options.tolerance=0.1", "solver.options.restarts=0"});
    const auto result = pemo::tasks::solveTask(task, task.spec.solverOptions, log);
    EXPECT_EQ(result.solve.status, pemo::solvers::SolveStatus::NotOptimal)
        << pemo::solvers::toString(result.solve.status) << ": " << result.solve.message;
    EXPECT_FALSE(result.success(task.spec.verify.tolerance));
    EXPECT_LE(result.verification.worst(), task.spec.verify.tolerance) << "feasible";
    EXPECT_FALSE(result.solve.optimality.certified);
    EXPECT_GT(result.solve.optimality.stationarity, 1e-3) << result.solve.optimality.describe();
    // Feasible and strictly slower than the optimum (on the calibrated arm Ipopt's early stop
    // is within 0.4 % of it), yet refused: closeness in value is not optimality.
    EXPECT_GT(result.trajectory.finalTime(), (1 + 1e-3) * reference) << "the optimum is shorter";
    EXPECT_TRUE(result.continuations.empty());
  }
}

// The same early stop with one restart: pemo restarts the backend from that point with the
// tolerance tightened by 1e-4, says so, and the restart gets closer to stationarity.
TEST(TasksSolveOptimality, AContinuationRestartsFromAnEarlyStop) {
  std::ostringstream sink;
  pemo::Log log(pemo::Verbosity::Normal, sink);
  auto stopped = pemo::test::exampleTask(
      "humanoid_arm/time_optimal.yaml",
      {"solver.backend=slsqp", "solver.options.tolerance=0.1", "solver.options.restarts=0"});
  const auto early = pemo::tasks::solveTask(stopped, stopped.spec.solverOptions, log);
  ASSERT_EQ(early.solve.status, pemo::solvers::SolveStatus::NotOptimal);
  auto task = pemo::test::exampleTask("humanoid_arm/time_optimal.yaml",
                                      {"solver.backend=slsqp", "solver.options.tolerance=0.1",
                                       "solver.options.restarts=1", "verify.refine=false"});
  const auto result = pemo::tasks::solveTask(task, task.spec.solverOptions, log);
  ASSERT_EQ(result.continuations.size(), 1u);
  const auto& c = result.continuations.front();
  EXPECT_EQ(c.round, 1);
  EXPECT_DOUBLE_EQ(c.restart.tolerance, 1e-5);
  EXPECT_NE(c.restart.before.find("stationarity"), std::string::npos) << c.restart.before;
  EXPECT_GT(c.restart.iterations, 0);
  EXPECT_GT(result.iterations, early.iterations) << "the restart's work is counted";
  EXPECT_LT(result.solve.optimality.stationarity, early.solve.optimality.stationarity);
  EXPECT_LT(result.trajectory.finalTime(), early.trajectory.finalTime());
  EXPECT_NE(sink.str().find("continue: round 1 stopped at a point not shown optimal"),
            std::string::npos)
      << sink.str();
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
          // Unscaled: with preconditioning the two runs' paths differ so much that on
          // time_optimal they end at the arm's two certified first-order optima (t_f 0.830393 s
          // screened, 0.830752 s with every row), which says nothing about screening.
          {"solver.backend=slsqp", "solver.options.nlopt.precondition=0",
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
