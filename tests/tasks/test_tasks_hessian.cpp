// The partitioned quasi-Newton Hessian of the point-to-point problem: its structure, the exact
// terms of the velocity hull rows, and that every element learns from the true change of its
// gradient (the secant condition summed over the elements).

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "pemo/core/error.hpp"
#include "pemo/tasks/point_to_point.hpp"
#include "task_fixtures.hpp"

namespace {

using pemo::tasks::PointToPointProblem;
using pemo::test::denseHessian;
using pemo::test::lagrangianGradient;

constexpr const char* kSr1 = "solver.hessian=partitioned_sr1";

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

Eigen::VectorXd perturbedGuess(const PointToPointProblem& problem, std::mt19937& rng,
                               bool freeTime) {
  std::normal_distribution<double> noise(0.0, 0.05);
  Eigen::VectorXd x = problem.initialGuess();
  for (int v = 0; v < x.size(); ++v) x[v] += noise(rng);
  if (freeTime) x[x.size() - 1] = 0.8;
  return x;
}

TEST(TasksHessian, StructureIsTheLowerTriangleWithoutDuplicates) {
  auto task = pemo::test::exampleTask("humanoid_arm/time_optimal.yaml", {kSr1});
  PointToPointProblem problem(task.model, task.spec, *task.cost);
  ASSERT_TRUE(problem.hasHessian());
  const auto structure = problem.hessianStructure();
  std::set<std::pair<int, int>> seen;
  const int n = problem.numVariables();
  for (const auto& e : structure) {
    EXPECT_GE(e.row, e.col);
    EXPECT_LT(e.row, n);
    EXPECT_GE(e.col, 0);
    EXPECT_TRUE(seen.insert({e.row, e.col}).second) << e.row << ", " << e.col;
  }
  // t_f couples with every variable, and each diagonal entry is there.
  for (int v = 0; v < n; ++v) {
    EXPECT_TRUE(seen.count({n - 1, v})) << v;
    EXPECT_TRUE(seen.count({v, v})) << v;
  }
}

TEST(TasksHessian, ExactByDefaultLimitedMemoryLeavesTheHessianToTheBackend) {
  auto task = pemo::test::exampleTask("humanoid_arm/time_optimal.yaml");
  EXPECT_EQ(task.spec.hessian, pemo::tasks::HessianApproximation::Exact);
  EXPECT_TRUE(PointToPointProblem(task.model, task.spec, *task.cost).hasHessian());
  auto lbfgs =
      pemo::test::exampleTask("humanoid_arm/time_optimal.yaml", {"solver.hessian=limited_memory"});
  EXPECT_FALSE(PointToPointProblem(lbfgs.model, lbfgs.spec, *lbfgs.cost).hasHessian());
  EXPECT_THROW(pemo::test::exampleTask("humanoid_arm/time_optimal.yaml", {"solver.hessian=newton"}),
               pemo::InputError);
  // Finite-difference runs get no Hessian built from exact gradients.
  for (const char* hessian : {kSr1, "solver.hessian=exact"}) {
    auto fd = pemo::test::exampleTask("humanoid_arm/joint_load.yaml",
                                      {hessian, "solver.derivatives=finite_difference"});
    EXPECT_FALSE(PointToPointProblem(fd.model, fd.spec, *fd.cost).hasHessian()) << hessian;
  }
}

// With only velocity hull rows (linear but for 1 / t_f) the first call, which has no curvature
// pairs yet, returns exactly their second derivatives: compare with central differences of the
// exact gradient.
TEST(TasksHessian, HullRowsGiveTheirExactSecondDerivatives) {
  auto task = pemo::test::exampleTask(
      "humanoid_arm/time_optimal.yaml",
      {"constraints.torque=false", "constraints.velocity=false", "constraints.position=false",
       "constraints.velocity_hull=true", kSr1});
  PointToPointProblem problem(task.model, task.spec, *task.cost);
  ASSERT_GT(problem.numConstraints(), 0);
  std::mt19937 rng(3);
  const Eigen::VectorXd x = perturbedGuess(problem, rng, true);
  std::uniform_real_distribution<double> multiplier(-1.0, 1.0);
  Eigen::VectorXd lambda(problem.numConstraints());
  for (int r = 0; r < lambda.size(); ++r) lambda[r] = multiplier(rng);
  const Eigen::MatrixXd H = denseHessian(problem, x, 0.0, lambda);
  const Eigen::MatrixXd fd = pemo::test::differencedHessian(problem, x, 0.0, lambda);
  ASSERT_GT(fd.cwiseAbs().maxCoeff(), 1e-3);  // the t_f terms are there to check
  EXPECT_LE((H - fd).cwiseAbs().maxCoeff(), 1e-6 * fd.cwiseAbs().maxCoeff());
}

// evalHessian reuses the derivative pass of an evalDerivatives call at the same point; whatever
// else was evaluated in between, the Hessian must come out the same as from a fresh pass.
TEST(TasksHessian, SameValuesWhateverWasEvaluatedBefore) {
  // A cost whose gradient changes with x (time_optimal's does not), and free t_f.
  auto task = pemo::test::exampleTask("humanoid_arm/joint_load.yaml",
                                      {kSr1, "trajectory.final_time={free: true, initial: 1.0}"});
  PointToPointProblem fresh(task.model, task.spec, *task.cost);
  PointToPointProblem reused(task.model, task.spec, *task.cost);
  std::mt19937 rng(5);
  const Eigen::VectorXd x0 = perturbedGuess(fresh, rng, true);
  const Eigen::VectorXd x1 = perturbedGuess(fresh, rng, true);
  const Eigen::VectorXd x2 = perturbedGuess(fresh, rng, true);
  Eigen::VectorXd lambda(fresh.numConstraints());
  std::uniform_real_distribution<double> multiplier(-1.0, 1.0);
  for (int r = 0; r < lambda.size(); ++r) lambda[r] = multiplier(rng);
  // The reference: an evaluation elsewhere before each call, so that every call makes its own
  // derivative pass.
  double f = 0.0;
  Eigen::VectorXd c(fresh.numConstraints());
  const auto reference = [&](const Eigen::VectorXd& x) {
    fresh.evalValues(x + Eigen::VectorXd::Constant(x.size(), 0.01), f, c);
    return denseHessian(fresh, x, 1.0, lambda);
  };
  const Eigen::MatrixXd H0 = reference(x0);
  const Eigen::MatrixXd H1 = reference(x1);
  const Eigen::MatrixXd H1again = reference(x1);
  const Eigen::MatrixXd H2 = reference(x2);

  lagrangianGradient(reused, x0, 1.0, lambda);  // derivative pass at x0, then reused
  EXPECT_EQ(denseHessian(reused, x0, 1.0, lambda), H0);
  lagrangianGradient(reused, x1, 1.0, lambda);
  reused.evalValues(x2, f, c);  // overwrites the per-sample state of the pass at x1
  EXPECT_EQ(denseHessian(reused, x1, 1.0, lambda), H1);
  lagrangianGradient(reused, x1, 1.0, lambda);
  EXPECT_EQ(denseHessian(reused, x1, 1.0, lambda), H1again);

  // A second call at the same point, with no derivative pass between, must not reuse buffers
  // the first one has swapped away (they hold x0's pieces); the next update shows it.
  PointToPointProblem twice(task.model, task.spec, *task.cost);
  denseHessian(twice, x0, 1.0, lambda);
  lagrangianGradient(twice, x1, 1.0, lambda);
  denseHessian(twice, x1, 1.0, lambda);
  EXPECT_EQ(denseHessian(twice, x1, 1.0, lambda), H1again);
  EXPECT_EQ(denseHessian(twice, x2, 1.0, lambda), H2);
}

struct SecantCase {
  std::string problem;
  std::vector<std::string> overrides;
  bool freeTime;
  std::string label;
};

class TasksHessianSecant : public ::testing::TestWithParam<SecantCase> {};

// One step from x0 to x1 at the same multipliers. Every element starts at zero, so when every
// element applied its pair, H(x1) s = Σ_k A_kᵀ y_k must equal the change of the exact
// Lagrangian gradient; a wrong element gradient, coordinate map or assembly breaks it.
TEST_P(TasksHessianSecant, OneStepReproducesTheGradientChange) {
  const auto& c = GetParam();
  // Sampled velocity rows instead of the hull: the hull rows' exact terms meet the identity
  // only to O(|s|²) (HullRowsGiveTheirExactSecondDerivatives checks them).
  auto task = pemo::test::exampleTask(
      c.problem,
      with(c.overrides, {kSr1, "constraints.velocity_hull=false", "constraints.velocity=true"}));
  PointToPointProblem problem(task.model, task.spec, *task.cost,
                              {{0.123, pemo::tasks::LimitKind::Torque, 0}});
  std::mt19937 rng(11);
  const Eigen::VectorXd x0 = perturbedGuess(problem, rng, c.freeTime);
  std::normal_distribution<double> step(0.0, 1e-4);
  Eigen::VectorXd s(x0.size());
  for (int v = 0; v < s.size(); ++v) s[v] = step(rng);
  const Eigen::VectorXd x1 = x0 + s;
  std::uniform_real_distribution<double> multiplier(-1.0, 1.0);
  Eigen::VectorXd lambda(problem.numConstraints());
  for (int r = 0; r < lambda.size(); ++r) lambda[r] = multiplier(rng);

  denseHessian(problem, x0, 0.7, lambda);
  const Eigen::MatrixXd H = denseHessian(problem, x1, 0.7, lambda);
  const auto& updates = problem.hessianUpdates();
  ASSERT_EQ(updates.skipped, 0) << updates.applied << " applied";
  ASSERT_GT(updates.applied, 0);
  const Eigen::VectorXd y =
      lagrangianGradient(problem, x1, 0.7, lambda) - lagrangianGradient(problem, x0, 0.7, lambda);
  const Eigen::VectorXd Hs = H * s;
  ASSERT_GT(y.cwiseAbs().maxCoeff(), 0.0);
  for (int v = 0; v < y.size(); ++v)
    EXPECT_NEAR(Hs[v], y[v], 1e-6 * y.cwiseAbs().maxCoeff()) << "entry " << v;
}

INSTANTIATE_TEST_SUITE_P(
    PaperArm, TasksHessianSecant,
    ::testing::Values(
        SecantCase{"humanoid_arm/joint_load.yaml", {}, false, "joint_load_fixed_tf"},
        SecantCase{"humanoid_arm/joint_load.yaml",
                   {"trajectory.final_time={free: true, initial: 1.0}"},
                   true,
                   "joint_load_free_tf"},
        SecantCase{"humanoid_arm/time_optimal.yaml", {}, true, "time_optimal_free_tf"},
        SecantCase{"humanoid_arm/vertical_torque.yaml", {}, false, "vertical_torque_fixed_tf"}),
    [](const auto& info) { return info.param.label; });

}  // namespace
