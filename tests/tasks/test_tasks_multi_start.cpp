// Multi-start solving: start 0 is the plain solve, the others are perturbed with fixed seeds,
// the best successful one is kept, and threads change nothing but the wall time.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "pemo/core/error.hpp"
#include "pemo/tasks/multi_start.hpp"
#include "pemo/tasks/point_to_point.hpp"
#include "task_fixtures.hpp"

namespace {

using pemo::tasks::solveTask;
using pemo::tasks::solveTaskFromStarts;

TEST(TasksMultiStart, StartSpecPerturbsEveryStartButTheFirstWithItsOwnSeed) {
  auto task = pemo::test::exampleTask("humanoid_arm/joint_load.yaml", {"trajectory.seed=7"});
  task.spec.starts.perturbation = 0.03;
  const auto s0 = pemo::tasks::startSpec(task.spec, 0);
  const auto s3 = pemo::tasks::startSpec(task.spec, 3);
  EXPECT_EQ(s0.trajectory.initialPerturbation, 0.0);
  EXPECT_EQ(s0.trajectory.seed, 7u);
  EXPECT_EQ(s3.trajectory.initialPerturbation, 0.03);
  EXPECT_EQ(s3.trajectory.seed, 9u);  // seed + k - 1
}

TEST(TasksMultiStart, KeepsTheBestStartAndListsEveryOneTheSameOnOneOrTwoThreads) {
  std::ostringstream sink;
  pemo::Log log(pemo::Verbosity::Quiet, sink);
  auto task = pemo::test::exampleTask("humanoid_arm/vertical_torque.yaml",
                                      {"solver.starts=4", "solver.start_perturbation=0.05"});
  const double tolerance = task.spec.verify.tolerance;
  const auto serial = solveTaskFromStarts(task, task.spec.solverOptions, log, 1);
  const auto parallel = solveTaskFromStarts(task, task.spec.solverOptions, log, 2);
  ASSERT_EQ(serial.starts.size(), 4u);
  ASSERT_EQ(parallel.starts.size(), 4u);
  int succeeded = 0;
  for (int k = 0; k < 4; ++k) {
    SCOPED_TRACE(k);
    const auto& a = serial.starts[static_cast<std::size_t>(k)];
    EXPECT_EQ(a.index, k);
    EXPECT_EQ(a.objective, parallel.starts[static_cast<std::size_t>(k)].objective);
    EXPECT_EQ(a.iterations, parallel.starts[static_cast<std::size_t>(k)].iterations);
    if (a.success) {
      ++succeeded;
      EXPECT_LE(serial.cost, a.objective);
    }
  }
  ASSERT_GT(succeeded, 0);
  EXPECT_TRUE(serial.success(tolerance));
  EXPECT_EQ(serial.cost, serial.starts[static_cast<std::size_t>(serial.bestStart)].objective);
  EXPECT_EQ(serial.bestStart, parallel.bestStart);
  // The starts differ: the perturbation reaches the solver.
  EXPECT_NE(serial.starts[1].objective, serial.starts[2].objective);

  // Start 0 is the task solved as it is.
  auto plain = pemo::test::exampleTask("humanoid_arm/vertical_torque.yaml");
  const auto single = solveTask(plain, plain.spec.solverOptions, log);
  EXPECT_EQ(single.cost, serial.starts[0].objective);
  EXPECT_EQ(single.iterations, serial.starts[0].iterations);
}

// Free via times: a perturbed start moves the control points and starts at the same via times;
// every start reports its own solved times.
TEST(TasksMultiStart, StartsWithFreeViaTimesShareTheirInitialTimes) {
  std::ostringstream sink;
  pemo::Log log(pemo::Verbosity::Quiet, sink);
  auto task = pemo::test::taskFromFile(
      std::string(PEMO_SOURCE_DIR) + "/tests/tasks/ur5_free_via_problem.yaml",
      {"solver.backend=ipopt", "solver.starts=2", "solver.start_perturbation=0.05"});
  pemo::tasks::PointToPointProblem own(task.model, task.spec, *task.cost);
  const auto perturbedSpec = pemo::tasks::startSpec(task.spec, 1);
  pemo::tasks::PointToPointProblem perturbed(task.model, perturbedSpec, *task.cost);
  const Eigen::VectorXd a = own.initialGuess(), b = perturbed.initialGuess();
  EXPECT_EQ(a.tail(2), b.tail(2));
  EXPECT_GT((a - b).cwiseAbs().maxCoeff(), 1e-3);
  const auto result = solveTaskFromStarts(task, task.spec.solverOptions, log, 1);
  ASSERT_EQ(result.starts.size(), 2u);
  EXPECT_TRUE(result.success(task.spec.verify.tolerance));
  ASSERT_EQ(result.viaTimes.size(), 3);
  EXPECT_EQ(result.viaTimes, own.viaTimes(result.solve.x));
}

TEST(TasksMultiStart, OneStartIsThePlainSolve) {
  std::ostringstream sink;
  pemo::Log log(pemo::Verbosity::Quiet, sink);
  auto task = pemo::test::exampleTask("humanoid_arm/joint_load.yaml");
  const auto a = solveTaskFromStarts(task, task.spec.solverOptions, log);
  const auto b = solveTask(task, task.spec.solverOptions, log);
  EXPECT_TRUE(a.starts.empty());
  EXPECT_EQ(a.cost, b.cost);
}

TEST(TasksMultiStart, ProblemFileKeysAreChecked) {
  for (const char* bad : {"solver.starts=0", "solver.starts=1001", "solver.starts=two",
                          "solver.start_perturbation=-1"}) {
    SCOPED_TRACE(bad);
    try {
      pemo::test::exampleTask("humanoid_arm/joint_load.yaml", {bad});
      ADD_FAILURE() << "accepted";
    } catch (const pemo::InputError& e) {
      const std::string key = std::string(bad).substr(0, std::string(bad).find('='));
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
