// stoppedTaskResult(): the result a watchdog writes for a solve it ended from outside must be
// the one the problem itself describes at that point: its trajectory, its J and scaled
// objective, its dense-grid verification.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "pemo/core/error.hpp"
#include "pemo/tasks/point_to_point.hpp"
#include "pemo/tasks/stopped_solve.hpp"
#include "task_fixtures.hpp"

namespace {

using pemo::solvers::SolveStatus;

class TasksStoppedSolve : public ::testing::TestWithParam<std::string> {};

TEST_P(TasksStoppedSolve, TheResultAtAnIterateIsTheProblemsOwn) {
  auto task = pemo::test::exampleTask("humanoid_arm/" + GetParam() + ".yaml");
  pemo::tasks::PointToPointProblem problem(task.model, task.spec, *task.cost);
  // A point away from the guess, as a backend's iterate would be.
  Eigen::VectorXd x = problem.initialGuess();
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += 0.05 * std::sin(1.0 + 3.0 * i);
  double f = 0.0;
  Eigen::VectorXd c(problem.numConstraints());
  problem.evalValues(x, f, c);

  const auto result =
      pemo::tasks::stoppedTaskResult(task, x, SolveStatus::TimeLimit, "stopped", 7, 1.5);
  EXPECT_EQ(result.solve.status, SolveStatus::TimeLimit);
  EXPECT_EQ(result.solve.message, "stopped");
  EXPECT_EQ(result.solve.solver, task.spec.solver);
  EXPECT_EQ(result.solve.x, x);
  EXPECT_EQ(result.iterations, 7);
  EXPECT_EQ(result.solveTime, 1.5);
  EXPECT_FALSE(result.solve.optimality.certified);
  EXPECT_FALSE(result.success(task.spec.verify.tolerance));
  EXPECT_NEAR(result.solve.objective, f, 1e-12 * std::max(1.0, std::abs(f)));
  const double J = f / problem.objectiveScale();
  EXPECT_NEAR(result.cost, J, 1e-12 * std::max(1.0, std::abs(J)));
  const auto expected = problem.trajectory(x);
  EXPECT_EQ(result.trajectory.controlPoints(), expected.controlPoints());
  EXPECT_EQ(result.trajectory.finalTime(), expected.finalTime());
  EXPECT_EQ(result.initialGuess.controlPoints(),
            problem.trajectory(problem.initialGuess()).controlPoints());
  EXPECT_EQ(result.constraintSamples, static_cast<int>(problem.sampleTaus().size()));
  // On the grid only: the time is up, and the search between grid points costs more.
  const auto onGrid = pemo::tasks::verifyTrajectory(task, expected, false);
  EXPECT_EQ(result.verification.worst(), onGrid.worst());
  EXPECT_EQ(result.verification.peaksSearched, 0);
  const auto searched = pemo::tasks::verifyTrajectory(task, expected);
  EXPECT_GT(searched.peaksSearched, 0);
  EXPECT_GE(searched.worst(), onGrid.worst());
  EXPECT_EQ(result.verification.gridPoints,
            task.spec.verify.density * (task.spec.trajectory.samples - 1) + 1);
}

// Free via times are variables too: the stopped result reports the iterate's.
TEST(TasksStoppedSolveFreeVia, ReportsTheIteratesViaTimes) {
  auto task = pemo::test::taskFromFile(std::string(PEMO_SOURCE_DIR) +
                                       "/tests/tasks/ur5_free_via_problem.yaml");
  pemo::tasks::PointToPointProblem problem(task.model, task.spec, *task.cost);
  Eigen::VectorXd x = problem.initialGuess();
  x[x.size() - 2] = 0.3;
  x[x.size() - 1] = 0.45;
  const auto result =
      pemo::tasks::stoppedTaskResult(task, x, SolveStatus::TimeLimit, "stopped", 3, 1.0);
  EXPECT_EQ(result.viaTimes, Eigen::Vector3d(0.3, 0.45, 0.7));
  EXPECT_EQ(result.viaTimes, problem.viaTimes(x));
  EXPECT_EQ(result.trajectory.controlPoints(), problem.trajectory(x).controlPoints());
}

TEST_P(TasksStoppedSolve, WithoutAnIterateTheResultIsTheInitialGuess) {
  auto task = pemo::test::exampleTask("humanoid_arm/" + GetParam() + ".yaml");
  pemo::tasks::PointToPointProblem problem(task.model, task.spec, *task.cost);
  double f = 0.0;
  Eigen::VectorXd c(problem.numConstraints());
  problem.evalValues(problem.initialGuess(), f, c);
  const auto result =
      pemo::tasks::stoppedTaskResult(task, {}, SolveStatus::TimeLimit, "before any iterate", 0, 0);
  EXPECT_EQ(result.solve.x, problem.initialGuess());
  EXPECT_EQ(result.trajectory.controlPoints(), result.initialGuess.controlPoints());
  EXPECT_NEAR(result.solve.objective, f, 1e-12 * std::max(1.0, std::abs(f)));
  EXPECT_NEAR(result.cost, f / problem.objectiveScale(),
              1e-9 * std::abs(f / problem.objectiveScale()));
}

TEST_P(TasksStoppedSolve, AnIterateOfAnotherSizeIsRefused) {
  auto task = pemo::test::exampleTask("humanoid_arm/" + GetParam() + ".yaml");
  EXPECT_THROW(pemo::tasks::stoppedTaskResult(task, Eigen::VectorXd::Zero(3),
                                              SolveStatus::TimeLimit, "", 0, 0),
               pemo::InputError);
}

// joint_load: a wrench cost at a fixed t_f; time_optimal: t_f among the variables.
INSTANTIATE_TEST_SUITE_P(Examples, TasksStoppedSolve,
                         ::testing::Values("joint_load", "time_optimal"));

}  // namespace
