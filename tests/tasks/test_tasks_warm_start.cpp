// Warm starts across refinement rounds: the multipliers of one round's rows reach the same rows
// of the next round's problem, and Ipopt restarted from a solution and its multipliers is quick.

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "pemo/core/error.hpp"
#include "pemo/solvers/registry.hpp"
#include "pemo/tasks/point_to_point.hpp"
#include "pemo/tasks/task.hpp"
#include "task_fixtures.hpp"

namespace {

using pemo::tasks::LimitKind;
using pemo::tasks::PointToPointProblem;

void expectMultipliersFollowTheirRows(const pemo::tasks::Task& task) {
  const std::vector<pemo::tasks::RefinementRow> first{{0.123, LimitKind::Torque, 0},
                                                      {0.7005, LimitKind::Torque, 1}};
  std::vector<pemo::tasks::RefinementRow> second = first;
  second.push_back({0.123, LimitKind::Torque, 2});   // same time, another joint
  second.push_back({0.0505, LimitKind::Torque, 1});  // a new time before all others
  second.push_back({0.5005, LimitKind::Torque, 0});  // and one between them
  PointToPointProblem previous(task.model, task.spec, *task.cost, first);
  PointToPointProblem next(task.model, task.spec, *task.cost, second);
  ASSERT_EQ(next.numConstraints(), previous.numConstraints() + 3);
  EXPECT_EQ(next.objectiveScale(), previous.objectiveScale()) << "so no rescaling is needed";

  // Each row's value at one x identifies it: a carried multiplier must equal the next problem's
  // value of the row it lands on. The offset keeps carried values away from the 0 of new rows.
  const Eigen::VectorXd x = previous.initialGuess();
  double f = 0.0;
  Eigen::VectorXd cPrevious(previous.numConstraints());
  Eigen::VectorXd cNext(next.numConstraints());
  previous.evalValues(x, f, cPrevious);
  next.evalValues(x, f, cNext);
  const double offset = 10.0;
  const Eigen::VectorXd carried = next.multipliersFrom(previous, cPrevious.array() + offset);
  ASSERT_EQ(carried.size(), next.numConstraints());
  int kept = 0;
  int fresh = 0;
  for (int r = 0; r < next.numConstraints(); ++r) {
    if (carried[r] == 0.0) {
      ++fresh;
    } else {
      ++kept;
      EXPECT_NEAR(carried[r] - offset, cNext[r], 1e-12) << "row " << r;
    }
  }
  EXPECT_EQ(kept, previous.numConstraints());
  EXPECT_EQ(fresh, 3);
  // By position the rows would not match: the new sample at 0.0505 shifts all later rows.
  EXPECT_GT((cNext.head(previous.numConstraints()) - cPrevious).lpNorm<Eigen::Infinity>(), 1e-3);

  EXPECT_THROW(next.multipliersFrom(previous, Eigen::VectorXd::Zero(3)), pemo::InputError);
}

TEST(TasksWarmStart, MultipliersFollowTheirRowsNotTheirPositions) {
  // joint_load: torque rows at the samples, then the velocity hull rows.
  expectMultipliersFollowTheirRows(pemo::test::exampleTask("humanoid_arm/joint_load.yaml"));
  // Via points at free times: their rows and the order row are at no sample.
  expectMultipliersFollowTheirRows(pemo::test::taskFromFile(
      std::string(PEMO_SOURCE_DIR) + "/tests/tasks/ur5_free_via_problem.yaml"));
}

TEST(TasksWarmStart, IpoptFromItsOwnSolutionAndMultipliersTakesFarFewerIterations) {
  // With pemo's partitioned SR1 Hessian Ipopt runs its monotone barrier, so a restart from x
  // alone climbs back to mu = 0.1 and wanders off (441 iterations, more than the cold 79). With
  // L-BFGS the restarted Hessian memory, not the barrier, dominates such a restart.
  // The arm with its drives as first assumed (rotor scale 1, docs/humanoid-arm.md), which these
  // counts were measured on: on the calibrated arm the secant Hessian, which a restart learns
  // anew, dominates the warm restart too (cold 141, x alone 230, warm 73).
  auto task = pemo::test::exampleTask(
      "humanoid_arm/time_optimal.yaml",
      {"solver.hessian=partitioned_sr1", "model.actuators.shoulder_flexion.rotor_inertia=1.0e-4",
       "model.actuators.shoulder_flexion.gear_ratio=100",
       "model.actuators.shoulder_abduction.rotor_inertia=1.2e-4",
       "model.actuators.shoulder_abduction.gear_ratio=100",
       "model.actuators.elbow.rotor_inertia=3.0e-5", "model.actuators.elbow.gear_ratio=100"});
  auto ipopt = pemo::solvers::makeSolver("ipopt");
  PointToPointProblem cold(task.model, task.spec, *task.cost);
  const auto first = ipopt->solve(cold, task.spec.solverOptions);
  ASSERT_TRUE(first.success()) << first.backendMessage;
  ASSERT_EQ(first.constraintMultipliers.size(), cold.numConstraints());
  ASSERT_EQ(first.boundMultipliers.size(), cold.numVariables());

  PointToPointProblem primalOnly(task.model, task.spec, *task.cost);
  primalOnly.setInitialGuess(first.x);
  const auto restarted = ipopt->solve(primalOnly, task.spec.solverOptions);

  PointToPointProblem warm(task.model, task.spec, *task.cost);
  warm.setInitialGuess(first.x);
  const auto second =
      ipopt->solve(warm, task.spec.solverOptions,
                   pemo::solvers::DualStart{first.constraintMultipliers, first.boundMultipliers});
  ASSERT_TRUE(second.success()) << second.backendMessage;
  EXPECT_NEAR(second.objective, first.objective, 1e-5 * first.objective);
  EXPECT_LE(3 * second.iterations, first.iterations)
      << "cold " << first.iterations << ", from x alone " << restarted.iterations << ", warm "
      << second.iterations;
  EXPECT_LE(4 * second.iterations, restarted.iterations);
}

}  // namespace

namespace {

pemo::tasks::TaskResult solveSlsqp(const std::string& example, const char* precondition) {
  auto task = pemo::test::exampleTask(example, {"solver.backend=slsqp"});
  task.spec.solverOptions.backendOptions["nlopt.precondition"] = precondition;
  std::ostringstream sink;
  pemo::Log log(pemo::Verbosity::Quiet, sink);
  return pemo::tasks::solveTask(task, task.spec.solverOptions, log);
}

// SLSQP's runs start from the Lagrangian Hessian at their start point, weighted with the
// least-squares multipliers of the previous run, restart or refinement round: on the paper's
// joint_load it must end at the optimum the unscaled runs reach, verified and certified, and
// far sooner (measured: 8 against 227 evaluations).
TEST(TasksWarmStart, SlsqpInScaledVariablesEndsAtTheUnscaledCertifiedOptimumSooner) {
  const auto plain = solveSlsqp("humanoid_arm/joint_load.yaml", "0");
  const auto scaled = solveSlsqp("humanoid_arm/joint_load.yaml", "1");
  ASSERT_TRUE(plain.success(1e-6)) << plain.solve.message;
  ASSERT_TRUE(scaled.success(1e-6)) << scaled.solve.message;
  EXPECT_TRUE(scaled.solve.optimality.certified);
  EXPECT_NEAR(scaled.cost, plain.cost, 1e-6 * plain.cost);
  EXPECT_LE(4 * scaled.iterations, plain.iterations)
      << "scaled " << scaled.iterations << ", plain " << plain.iterations;
}

}  // namespace
