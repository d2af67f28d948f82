#include <gtest/gtest.h>
#include <unistd.h>
#include <filesystem>

#include <algorithm>

#include <cmath>
#include <sstream>
#include <string>

#include <Eigen/Geometry>

#include "pemo/core/atomic_file.hpp"
#include "pemo/tasks/task.hpp"
#include "pemo/tasks/task_links.hpp"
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

// Acceleration and jerk limits that bind on the time-optimal motion: both backends certify a
// solution whose q̈ and jerk, recomputed from the spline on a fine grid, stay within them, and
// t_f grows against the unlimited motion.
TEST(TasksSolveHodographHulls, AccelerationAndJerkLimitsHoldEverywhereWithBothBackends) {
  std::ostringstream sink;
  pemo::Log log(pemo::Verbosity::Quiet, sink);
  for (const std::string backend : {"slsqp", "ipopt"}) {
    SCOPED_TRACE(backend);
    auto free =
        pemo::test::exampleTask("humanoid_arm/time_optimal.yaml", {"solver.backend=" + backend});
    const double unlimited =
        pemo::tasks::solveTask(free, free.spec.solverOptions, log).trajectory.finalTime();
    auto task = pemo::test::exampleTask(
        "humanoid_arm/time_optimal.yaml",
        {"solver.backend=" + backend, "limits.shoulder_flexion.acceleration=8",
         "limits.shoulder_flexion.jerk=60", "limits.elbow.jerk=60"});
    const auto result = pemo::tasks::solveTask(task, task.spec.solverOptions, log);
    ASSERT_TRUE(result.solve.success()) << result.solve.message;
    EXPECT_TRUE(result.solve.optimality.certified) << result.solve.optimality.describe();
    EXPECT_LE(result.verification.worst(), 1e-6);
    const auto& traj = result.trajectory;
    const double tf = traj.finalTime();
    EXPECT_GT(tf, 1.05 * unlimited) << "the limits must bind";
    // The hulls hold for every t: a grid 10x finer than the dense one finds no violation.
    double acceleration = 0.0, jerk = 0.0;
    Eigen::VectorXd d(3);
    for (int m = 0; m <= 10000; ++m) {
      traj.derivative(tf * m / 10000.0, 2, d);
      acceleration = std::max(acceleration, std::abs(d[0]) / 8.0);
      traj.derivative(tf * m / 10000.0, 3, d);
      jerk = std::max({jerk, std::abs(d[0]) / 60.0, std::abs(d[2]) / 60.0});
    }
    EXPECT_LE(acceleration, 1.0 + 1e-6);
    EXPECT_LE(jerk, 1.0 + 1e-6);
    EXPECT_GT(std::max(acceleration, jerk), 0.98) << "one of them is active";
    EXPECT_NEAR(std::max(result.verification.jerk.value, result.verification.acceleration.value),
                std::max(acceleration, jerk) - 1.0, 1e-3);
  }
}

// The ur5 task-space example (goal pose, via point, table plane), smaller: both backends
// certify a solution whose goal pose and via point, recomputed from the spline, are met to
// 1e-6 and whose tool tip stays above the table on the dense grid.
TEST(TasksSolveTaskSpace, Ur5PoseViaPointAndTableHoldWithBothBackends) {
  std::ostringstream sink;
  pemo::Log log(pemo::Verbosity::Quiet, sink);
  for (const std::string backend : {"ipopt", "slsqp"}) {
    SCOPED_TRACE(backend);
    auto task = pemo::test::exampleTask(
        "robots/ur5_pose.yaml",
        {"solver.backend=" + backend, "trajectory.samples=40", "trajectory.control_points=12"});
    const auto result = pemo::tasks::solveTask(task, task.spec.solverOptions, log);
    ASSERT_TRUE(result.success(task.spec.verify.tolerance))
        << result.solve.message << " worst " << result.verification.worst();
    EXPECT_TRUE(result.solve.optimality.certified) << result.solve.optimality.describe();
    const auto& traj = result.trajectory;
    const double tf = traj.finalTime();
    const auto error = pemo::tasks::goalPoseError(task.model, task.spec, traj.position(tf));
    EXPECT_LE(error.position, 1e-6);
    EXPECT_LE(error.orientation, 1e-6);
    EXPECT_LT(traj.velocity(tf).norm(), 1e-8) << "the goal is a rest";
    const auto via = pemo::tasks::viaPointErrors(task.model, task.spec, traj, result.viaTimes);
    ASSERT_EQ(via.size(), 1u);
    EXPECT_LE(via[0].pose.position, 1e-6);
    const auto& plane = task.spec.workspace.at(0);
    const pemo::tasks::TaskLink tip{
        plane.link, pemo::multibody::BodyFrame{task.model.linkFrame(plane.link).body,
                                               task.model.linkFrame(plane.link).placement *
                                                   Eigen::Translation3d(plane.point)}};
    const int M = task.spec.verify.density * (task.spec.trajectory.samples - 1);
    Eigen::MatrixXd q(task.model.nq(), M + 1);
    for (int m = 0; m <= M; ++m) q.col(m) = traj.position(tf * m / M);
    const Eigen::Matrix3Xd p = pemo::tasks::linkPositions(task.model, tip, q);
    EXPECT_GE(p.row(2).minCoeff(), plane.offset - 1e-6);
    EXPECT_LT(p.row(2).minCoeff(), plane.offset + 1e-3) << "the table must be touched";
  }
}

// A tool pose with orientation and two joints' values as via points: both backends certify a
// solution that meets each, recomputed from the spline, within its tolerances.
TEST(TasksSolveTaskSpace, Ur5PoseAndJointViaPointsHoldWithBothBackends) {
  std::ostringstream sink;
  pemo::Log log(pemo::Verbosity::Quiet, sink);
  for (const std::string backend : {"ipopt", "slsqp"}) {
    SCOPED_TRACE(backend);
    auto task =
        pemo::test::taskFromFile(std::string(PEMO_SOURCE_DIR) + "/tests/tasks/ur5_via_problem.yaml",
                                 {"solver.backend=" + backend});
    const auto result = pemo::tasks::solveTask(task, task.spec.solverOptions, log);
    ASSERT_TRUE(result.success(task.spec.verify.tolerance))
        << result.solve.message << " worst " << result.verification.worst();
    EXPECT_TRUE(result.solve.optimality.certified) << result.solve.optimality.describe();
    const auto& vias = task.spec.viaPoints;
    ASSERT_EQ(vias.size(), 2u);
    const auto errors =
        pemo::tasks::viaPointErrors(task.model, task.spec, result.trajectory, result.viaTimes);
    EXPECT_LE(errors[0].pose.position, std::sqrt(3.0) * 0.001 + 1e-6);
    EXPECT_LE(errors[0].pose.orientation, 0.01 * std::sqrt(3.0) + 1e-6);
    EXPECT_LE(errors[1].joints, 1e-6);
    // Independently of viaPointErrors: the two joints at 0.7 t_f, and the other four free.
    const auto& traj = result.trajectory;
    const Eigen::VectorXd q = traj.position(0.7 * traj.finalTime());
    EXPECT_NEAR(q[task.model.jointIndex("shoulder_pan_joint")], 0.9, 1e-6);
    EXPECT_NEAR(q[task.model.jointIndex("elbow_joint")], 0.5, 1e-6);
    EXPECT_TRUE(std::isnan(vias[1].q[task.model.jointIndex("wrist_1_joint")]));
    const Eigen::MatrixXd q4 = traj.position(0.4 * traj.finalTime());
    const pemo::tasks::TaskLink tool{"tool0", task.model.linkFrame("tool0")};
    const Eigen::Vector3d p = pemo::tasks::linkPositions(task.model, tool, q4).col(0);
    EXPECT_LE((p - vias[0].pose.position).cwiseAbs().maxCoeff(), 0.001 + 1e-6);
  }
}

// Free via times (tests/tasks/ur5_free_via_problem.yaml): a tool pose and a wrist value at free
// times before two joints' values at 0.7. Both backends certify a solution that meets every via
// point at its solved time, recomputed from the spline, keeps the free times in order and inside
// (0, 0.7), and moves the pose's time far from its guess (0.7/3) to the same place.
void expectFreeViaSolutions(const std::vector<std::string>& overrides) {
  std::ostringstream sink;
  pemo::Log log(pemo::Verbosity::Quiet, sink);
  std::vector<Eigen::VectorXd> times;
  std::vector<double> finalTimes;
  for (const std::string backend : {"ipopt", "slsqp"}) {
    SCOPED_TRACE(backend);
    auto o = overrides;
    o.push_back("solver.backend=" + backend);
    auto task = pemo::test::taskFromFile(
        std::string(PEMO_SOURCE_DIR) + "/tests/tasks/ur5_free_via_problem.yaml", o);
    const auto result = pemo::tasks::solveTask(task, task.spec.solverOptions, log);
    ASSERT_TRUE(result.success(task.spec.verify.tolerance))
        << result.solve.message << " worst " << result.verification.worst();
    EXPECT_TRUE(result.solve.optimality.certified) << result.solve.optimality.describe();
    const Eigen::VectorXd& tau = result.viaTimes;
    ASSERT_EQ(tau.size(), 3);
    EXPECT_EQ(tau[2], 0.7);
    EXPECT_GE(tau[0], 0.01 - 1e-9);
    EXPECT_GE(tau[1] - tau[0], 0.01 - 1e-9);
    EXPECT_LE(tau[1], 0.69 + 1e-9);
    EXPECT_GT(std::abs(tau[0] - task.spec.viaPoints[0].time), 0.1) << "the time moved";
    const auto errors =
        pemo::tasks::viaPointErrors(task.model, task.spec, result.trajectory, result.viaTimes);
    EXPECT_LE(errors[0].pose.position, std::sqrt(3.0) * 0.001 + 1e-6);
    EXPECT_LE(errors[0].pose.orientation, 0.01 * std::sqrt(3.0) + 1e-6);
    const auto& traj = result.trajectory;
    const double tf = traj.finalTime();
    const pemo::tasks::TaskLink tool{"tool0", task.model.linkFrame("tool0")};
    const Eigen::MatrixXd q0 = traj.position(tau[0] * tf);
    const Eigen::Vector3d p = pemo::tasks::linkPositions(task.model, tool, q0).col(0);
    EXPECT_LE((p - task.spec.viaPoints[0].pose.position).cwiseAbs().maxCoeff(), 0.001 + 1e-6);
    EXPECT_LE(std::abs(traj.position(tau[1] * tf)[task.model.jointIndex("wrist_1_joint")] + 1.1),
              0.01 + 1e-6);
    EXPECT_NEAR(traj.position(0.7 * tf)[task.model.jointIndex("elbow_joint")], 0.5, 1e-6);
    times.push_back(tau);
    finalTimes.push_back(tf);
  }
  EXPECT_NEAR(times[0][0], times[1][0], 1e-3) << "both backends put the pose at one time";
  EXPECT_NEAR(finalTimes[0], finalTimes[1], 1e-4 * finalTimes[0]);
}

TEST(TasksSolveTaskSpace, Ur5FreeViaTimesHoldWithBothBackends) {
  expectFreeViaSolutions({});
}

// A free t_f and free via times together (τ is normalized: they are independent), time-optimal.
TEST(TasksSolveTaskSpace, Ur5FreeViaTimesWithFreeFinalTimeHoldWithBothBackends) {
  expectFreeViaSolutions({"cost.plugin=time_optimal", "cost.parameters={}",
                          "trajectory.final_time={free: true, initial: 2.0}"});
}

// The ur5 via problem started from a tool pose (the tool's at the problem's joint start, to six
// digits): the solve starts exactly at the inverse-kinematics solution, whose tool is there.
TEST(TasksSolveTaskSpace, Ur5StartPoseIsHeldAtItsInverseKinematicsSolution) {
  std::ostringstream sink;
  pemo::Log log(pemo::Verbosity::Quiet, sink);
  auto task = pemo::test::taskFromFile(
      std::string(PEMO_SOURCE_DIR) + "/tests/tasks/ur5_via_problem.yaml",
      {"solver.backend=ipopt",
       "start={link: tool0, position: [0.596829, 0.109216, 0.4522], orientation: {quaternion: "
       "[-0.130070, -0.694937, 0.695041, 0.130623]}, guess: [0, -1.2, 1.0, -1.0, -1.57, 0]}"});
  ASSERT_TRUE(task.spec.hasStartPose);
  const auto result = pemo::tasks::solveTask(task, task.spec.solverOptions, log);
  ASSERT_TRUE(result.success(task.spec.verify.tolerance)) << result.solve.message;
  const Eigen::VectorXd q0 = result.trajectory.position(0.0);
  EXPECT_LT((q0 - task.spec.start).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(result.trajectory.velocity(0.0).norm(), 1e-9) << "it starts at rest";
  const pemo::tasks::TaskLink tool{"tool0", task.model.linkFrame("tool0")};
  const Eigen::Vector3d p = pemo::tasks::linkPositions(task.model, tool, q0).col(0);
  EXPECT_LT((p - Eigen::Vector3d(0.596829, 0.109216, 0.4522)).norm(), 1e-9);
  EXPECT_LT(pemo::tasks::poseError(task.model, task.spec.startPose, q0).orientation, 1e-9);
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

// ur5 time-optimal from a guess of t_f on 30 samples, written as a problem file.
pemo::tasks::Task ur5StallTask(const std::string& initialTime,
                               const std::vector<std::string>& overrides) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("pemo_ur5_stall_" + std::to_string(::getpid()) + ".yaml");
  pemo::writeFileAtomically(
      file.string(),
      "model: {urdf: " + std::string(PEMO_ROBOTS_DIR) + "/ur5_robot.urdf" +
          "}\ntrajectory: {samples: 30, final_time: {free: true, initial: " + initialTime +
          "}}\nstart: [0, 0, 0, 0, 0, 0]\ngoal: [1.0, -1.0, 1.0, 0.5, 0.5, 0.5]\n"
          "cost: {plugin: time_optimal}\nsolver: {backend: slsqp}\n");
  auto task = pemo::test::taskFromFile(file.string(), overrides);
  std::filesystem::remove(file);
  return task;
}

bool isFallback(const pemo::tasks::Continuation& c) {
  return c.restart.variant == "from the initial guess, unscaled";
}

// From a 3 s guess preconditioned SLSQP stops short of stationarity in one of the refinement
// rounds (round 5); the restart from there, whose map keeps the problem's metric where the
// Lagrangian Hessian vanishes (the motions no active limit holds), reaches a certified optimum.
// When that map raised those directions to its floor, every restart stalled at stationarity 1.5e-3
// and only the fallback below got through.
TEST(TasksSolveOptimality, AnEarlyStoppedPreconditionedSlsqpSolveIsCertifiedByItsRestart) {
  pemo::Log log;
  auto task = ur5StallTask("3.0", {});
  const auto result = pemo::tasks::solveTask(task, task.spec.solverOptions, log);
  ASSERT_TRUE(result.success(task.spec.verify.tolerance)) << result.solve.message;
  ASSERT_FALSE(result.continuations.empty()) << "no round stops early any more";
  EXPECT_EQ(result.continuations.front().restart.status, "solved")
      << result.continuations.front().restart.after;
  EXPECT_TRUE(std::none_of(result.continuations.begin(), result.continuations.end(), isFallback));
}

// With a loose tolerance and one restart the run stalls through its restart, so the backend's
// fallback, one unscaled solve from the guess, runs and is listed; it stops early too, so pemo
// keeps the earlier point and reports it as not optimal.
TEST(TasksSolveOptimality, AStallThroughEveryRestartTriesTheUnscaledFallback) {
  pemo::Log log;
  auto task = ur5StallTask(
      "4.0", {"solver.options.tolerance=0.01", "solver.options.restarts=1", "verify.refine=false"});
  const auto result = pemo::tasks::solveTask(task, task.spec.solverOptions, log);
  const auto fallback =
      std::find_if(result.continuations.begin(), result.continuations.end(), isFallback);
  ASSERT_NE(fallback, result.continuations.end()) << "the solve no longer stalls";
  EXPECT_EQ(fallback->round, 1);
  EXPECT_EQ(fallback->restart.status, "not_optimal") << fallback->restart.after;
  EXPECT_EQ(result.solve.status, pemo::solvers::SolveStatus::NotOptimal);
  EXPECT_FALSE(result.solve.optimality.certified);
}

// The same early stop with one restart: pemo restarts the backend from that point with the
// tolerance tightened by 1e-4, says so, and the restart gets closer to stationarity. Whether the
// restart reaches the certificate turns on roundoff (the Release build: stationarity 1e-6, as
// tight as the tolerance; under the sanitizers it stalled at 5.4e-5, where a multiplier would
// need the wrong sign), and where it does not, the unscaled fallback follows it.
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
  ASSERT_FALSE(result.continuations.empty());
  const auto& c = result.continuations.front();
  EXPECT_FALSE(isFallback(c));
  if (result.continuations.size() > 1) {
    EXPECT_EQ(result.continuations.size(), 2u);
    EXPECT_TRUE(isFallback(result.continuations.back()));
  }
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
