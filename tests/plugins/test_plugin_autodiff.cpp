// The automatic-differentiation helper (cost_autodiff.hpp): the example effort_power cost,
// written once as a template, against the same cost with hand-written derivatives - the same
// values, gradients and Hessians at random samples of a problem (1e-12), the same optimum
// (1e-9).
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "pemo/core/log.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/dynamics.hpp"
#include "pemo/tasks/cost_check.hpp"
#include "pemo/tasks/task.hpp"

namespace {

const std::string kProblem =
    std::string(PEMO_SOURCE_DIR) + "/examples/humanoid_arm/joint_load.yaml";
const std::string kAutomatic = std::string(PEMO_TEST_BAD_PLUGIN_DIR) + "/pemo_cost_effort_power.so";
const std::string kHand =
    std::string(PEMO_TEST_BAD_PLUGIN_DIR) + "/pemo_cost_test_effort_power_hand.so";

pemo::tasks::Task task(const std::string& plugin, std::vector<std::string> more = {}) {
  more.push_back("cost.plugin=" + plugin);
  more.push_back("cost.parameters={power_weight: 0.5}");
  // An effort limit of the problem file's, which the cost must see.
  more.push_back("limits={elbow: {effort: 120}}");
  return pemo::tasks::loadTask(kProblem, more);
}

double relative(double a, double b) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-300});
}

TEST(AutoDiffCost, MatchesHandWrittenDerivatives) {
  auto automatic = task(kAutomatic);
  auto hand = task(kHand);
  const auto& model = hand.model;
  pemo::multibody::Data data(model);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto sample = hand.cost->makeSample();
  auto ga = automatic.cost->makeGradient(), gh = hand.cost->makeGradient();
  const int nz = pemo::tasks::sampleDimension(sample);
  Eigen::MatrixXd ha(nz, nz), hh(nz, nz);
  for (int k = 0; k < 20; ++k) {
    Eigen::VectorXd q(3), qd(3), qdd(3);
    for (int i = 0; i < 3; ++i) {
      q[i] = 0.5 * (hand.spec.limits.lower[i] + hand.spec.limits.upper[i]) + 0.3 * u(rng);
      qd[i] = hand.spec.limits.velocity[i] * u(rng);
      qdd[i] = 10.0 * u(rng);
    }
    pemo::multibody::computeInverseDynamics(model, data, q, qd, qdd);
    sample.t = 1.0 + u(rng);
    sample.q = q;
    sample.qd = qd;
    sample.qdd = qdd;
    sample.tau = data.tau;
    const double va = automatic.cost->running(sample, ga);
    const double vh = hand.cost->running(sample, gh);
    EXPECT_LE(relative(va, vh), 1e-12) << va << " vs " << vh;
    for (int m = 0; m < nz; ++m)
      EXPECT_NEAR(pemo::tasks::gradientEntry(ga, m), pemo::tasks::gradientEntry(gh, m),
                  1e-12 * std::max(1.0, std::abs(pemo::tasks::gradientEntry(gh, m))))
          << "entry " << m;
    ASSERT_TRUE(automatic.cost->secondDerivatives(true, sample, ha));
    ASSERT_TRUE(hand.cost->secondDerivatives(true, sample, hh));
    EXPECT_LE((ha - hh).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, hh.cwiseAbs().maxCoeff()))
        << "automatic\n"
        << ha << "\nhand\n"
        << hh;
  }
  // And both pass the check against central differences.
  const auto check =
      pemo::tasks::checkCostDerivatives(automatic.model, automatic.spec, *automatic.cost);
  EXPECT_EQ(check.failure(), nullptr) << pemo::tasks::formatCostCheck(check);
}

TEST(AutoDiffCost, GivesTheSameOptimumAsHandWritten) {
  pemo::Log log;
  log.setVerbosity(pemo::Verbosity::Quiet);
  const std::vector<std::string> small = {"trajectory.samples=30", "solver.backend=ipopt"};
  auto automatic = task(kAutomatic, small);
  auto hand = task(kHand, small);
  const auto ra = pemo::tasks::solveTask(automatic, automatic.spec.solverOptions, log);
  const auto rh = pemo::tasks::solveTask(hand, hand.spec.solverOptions, log);
  ASSERT_TRUE(rh.success(hand.spec.verify.tolerance)) << rh.solve.message;
  ASSERT_TRUE(ra.success(automatic.spec.verify.tolerance)) << ra.solve.message;
  EXPECT_LE(relative(ra.cost, rh.cost), 1e-9) << ra.cost << " vs " << rh.cost;
  ASSERT_EQ(ra.solve.x.size(), rh.solve.x.size());
  EXPECT_LE((ra.solve.x - rh.solve.x).cwiseAbs().maxCoeff(),
            1e-9 * rh.solve.x.cwiseAbs().maxCoeff());
}

}  // namespace
