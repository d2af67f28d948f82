// The shipped paper arm is calibrated (DESIGN.md §The paper's arm): its time-optimal motion
// takes the paper's 0.83 s, within 1 %, with both backends.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "pemo/tasks/task.hpp"
#include "task_fixtures.hpp"

namespace {

class TasksPaperArm : public ::testing::TestWithParam<std::string> {};

TEST_P(TasksPaperArm, TimeOptimalFinalTimeIsThePapers) {
  auto task =
      pemo::test::exampleTask("humanoid_arm/time_optimal.yaml", {"solver.backend=" + GetParam()});
  std::ostringstream sink;
  pemo::Log log(pemo::Verbosity::Quiet, sink);
  const auto result = pemo::tasks::solveTask(task, task.spec.solverOptions, log);
  ASSERT_TRUE(result.success(task.spec.verify.tolerance))
      << pemo::solvers::toString(result.solve.status) << ": " << result.solve.message;
  EXPECT_NEAR(result.trajectory.finalTime(), 0.83, 0.01 * 0.83);
}

INSTANTIATE_TEST_SUITE_P(Backends, TasksPaperArm, ::testing::Values("slsqp", "ipopt"));

}  // namespace
