// The watchdog's shared record of iterates, in one process: which of several starts' last
// iterates a stopped multi-start solve is written from.

#include <gtest/gtest.h>

#include "solve_watchdog.hpp"

namespace {

using pemo::app::SolveWatchdog;

void report(SolveWatchdog& watchdog, int start, double value, double objective, double violation,
            int iteration = 1) {
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(3, value);
  pemo::solvers::IterationInfo info;
  info.iteration = iteration;
  info.objective = objective;
  info.maxViolation = violation;
  info.x = &x;
  info.start = start;
  watchdog.record(info);
}

TEST(SolveWatchdog, KeepsEachStartsLastIterateAndPicksTheBestWithinTheTolerance) {
  SolveWatchdog watchdog(3, 3);
  EXPECT_EQ(watchdog.bestIterate(1e-6).x.size(), 0);
  report(watchdog, 0, 1.0, 5.0, 0.0, 0);
  report(watchdog, 1, 2.0, 3.0, 1e-3);
  report(watchdog, 2, 3.0, 4.0, 0.0);
  report(watchdog, 0, 0.5, 4.5, 0.0);  // start 0's last: still worse than start 2's
  const auto feasible = watchdog.bestIterate(1e-6);
  EXPECT_EQ(feasible.start, 2);
  EXPECT_EQ(feasible.x, Eigen::VectorXd::Constant(3, 3.0));
  // With a looser tolerance start 1 counts as feasible, and its objective is the least.
  const auto loose = watchdog.bestIterate(1e-2);
  EXPECT_EQ(loose.start, 1);
  EXPECT_EQ(loose.x, Eigen::VectorXd::Constant(3, 2.0));
  EXPECT_EQ(watchdog.iterations(), 3);  // iteration 0 is a starting point, not an iteration
}

TEST(SolveWatchdog, WithoutAFeasibleIterateTheLeastViolatedIsKept) {
  SolveWatchdog watchdog(3, 2);
  report(watchdog, 0, 1.0, -10.0, 0.1);
  report(watchdog, 1, 2.0, 10.0, 0.05);
  const auto best = watchdog.bestIterate(1e-6);
  EXPECT_EQ(best.start, 1);
  EXPECT_EQ(best.x, Eigen::VectorXd::Constant(3, 2.0));
}

TEST(SolveWatchdog, IteratesItCannotHoldAreNotRecorded) {
  SolveWatchdog watchdog(2, 1);
  report(watchdog, 0, 1.0, 1.0, 0.0);  // 3 variables, room for 2
  report(watchdog, 1, 1.0, 1.0, 0.0);  // no start 1
  pemo::solvers::IterationInfo none;   // before any evaluation
  watchdog.record(none);
  EXPECT_EQ(watchdog.bestIterate(1e-6).x.size(), 0);
  EXPECT_EQ(watchdog.iterations(), 0);
}

}  // namespace
