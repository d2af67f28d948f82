// Link kinematics in the cost sample: a plugin of ABI 2 from before them still loads; the
// example tool-point cost, hand-written, and its automatic-derivative twin agree in values,
// gradients and Hessians (1e-12) at random samples; the hand cost solves on ur5 to a
// certified, verified optimum with both backends, and the twin reaches Ipopt's (1e-9).
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "pemo/core/error.hpp"
#include "pemo/core/log.hpp"
#include "pemo/tasks/task.hpp"

namespace {

using pemo::tasks::CostLibrary;

const std::string kProblem =
    std::string(PEMO_SOURCE_DIR) + "/examples/robots/ur5_tool_acceleration.yaml";
const std::string kHand = std::string(PEMO_TEST_PLUGIN_DIR) + "/pemo_cost_tool_acceleration.so";
const std::string kAutomatic =
    std::string(PEMO_TEST_BAD_PLUGIN_DIR) + "/pemo_cost_test_tool_acceleration_autodiff.so";

pemo::tasks::Task toolTask(const std::string& plugin, std::vector<std::string> more = {}) {
  more.push_back("cost.plugin=" + plugin);
  more.push_back("cost.parameters={link: wrist_3_link, offset: [0.02, 0.05, 0.12], weight: 0.7}");
  return pemo::tasks::loadTask(kProblem, more);
}

double relative(double a, double b) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-300});
}

TEST(LinkCost, AbiTwoWithoutLinksLoadsAndEvaluates) {
  const auto library =
      CostLibrary::load(std::string(PEMO_TEST_BAD_PLUGIN_DIR) + "/pemo_cost_test_abi_v2.so");
  EXPECT_EQ(library->abiVersion(), 2u);
  EXPECT_EQ(library->descriptor().struct_size, PEMO_COST_DESCRIPTOR_V2_SIZE);
  EXPECT_EQ(library->links(), nullptr);
  EXPECT_TRUE(library->declaresParameters());
  pemo::tasks::CostModelInfo info;
  info.jointNames = {"a", "b"};
  info.jointRotation.assign(2, Eigen::Matrix3d::Identity());
  info.jointFrameFixed = {true, false};
  info.effort = Eigen::Vector2d(2.0, 4.0);
  info.linkNames = {"base", "tip"};
  auto cost = pemo::tasks::CostInstance::create(library, "", info);
  EXPECT_TRUE(cost->links().empty());
  auto sample = cost->makeSample();
  EXPECT_EQ(sample.link.cols(), 0);
  sample.tau << 1.0, 2.0;
  auto grad = cost->makeGradient();
  EXPECT_DOUBLE_EQ(cost->running(sample, grad), 0.25 + 0.25);
  EXPECT_DOUBLE_EQ(grad.tau[1], 2.0 * 2.0 / 16.0);
}

TEST(LinkCost, UnknownLinkNamesItsParameter) {
  try {
    pemo::tasks::loadTask(kProblem, {"cost.parameters={link: hand}"});
    FAIL() << "no error for an unknown link";
  } catch (const pemo::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("cost.parameters.link: unknown link 'hand' (links: world, base_link, "),
              std::string::npos)
        << message;
  }
}

TEST(LinkCost, AutomaticAndHandWrittenDerivativesAgree) {
  auto hand = toolTask(kHand);
  auto automatic = toolTask(kAutomatic);
  ASSERT_EQ(hand.cost->links().size(), 1u);
  EXPECT_EQ(hand.cost->links()[0].name, "wrist_3_link");
  EXPECT_EQ(hand.cost->links()[0].offset, Eigen::Vector3d(0.02, 0.05, 0.12));
  EXPECT_EQ(hand.cost->links()[0].key, "link");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto sample = hand.cost->makeSample();
  auto gh = hand.cost->makeGradient(), ga = automatic.cost->makeGradient();
  const int nz = pemo::tasks::sampleDimension(sample);
  EXPECT_EQ(nz, 1 + 4 * 6 + PEMO_COST_LINK_SIZE);
  Eigen::MatrixXd hh(nz, nz), ha(nz, nz);
  for (int k = 0; k < 10; ++k) {
    // Every sample quantity at random: the cost reads only the point's acceleration.
    for (int m = 0; m < nz; ++m) pemo::tasks::sampleEntry(sample, m) = 3.0 * u(rng);
    const double vh = hand.cost->running(sample, gh);
    const double va = automatic.cost->running(sample, ga);
    EXPECT_GT(vh, 0.0);
    EXPECT_LE(relative(va, vh), 1e-12) << va << " vs " << vh;
    for (int m = 0; m < nz; ++m)
      EXPECT_NEAR(pemo::tasks::gradientEntry(ga, m), pemo::tasks::gradientEntry(gh, m),
                  1e-12 * std::max(1.0, std::abs(pemo::tasks::gradientEntry(gh, m))))
          << "entry " << m;
    EXPECT_DOUBLE_EQ(gh.link(PEMO_COST_LINK_ACCELERATION + 1, 0),
                     2.0 * 0.7 * sample.link(PEMO_COST_LINK_ACCELERATION + 1, 0));
    ASSERT_TRUE(hand.cost->secondDerivatives(true, sample, hh));
    ASSERT_TRUE(automatic.cost->secondDerivatives(true, sample, ha));
    EXPECT_LE((ha - hh).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_DOUBLE_EQ(hh.cwiseAbs().sum(), 3 * 2.0 * 0.7);
  }
}

TEST(LinkCost, SolvesCertifiedWithBothBackends) {
  pemo::Log log;
  log.setVerbosity(pemo::Verbosity::Quiet);
  const std::vector<std::string> small = {"trajectory.samples=25", "trajectory.control_points=10"};
  double ipopt = 0.0;
  for (const char* backend : {"ipopt", "slsqp"}) {
    auto more = small;
    more.push_back(std::string("solver.backend=") + backend);
    auto task = toolTask(kHand, more);
    const auto result = pemo::tasks::solveTask(task, task.spec.solverOptions, log);
    ASSERT_TRUE(result.success(task.spec.verify.tolerance))
        << backend << ": " << result.solve.message;
    if (std::string(backend) == "ipopt") ipopt = result.cost;
  }
  // (The backends stop at different certified local optima here, 0.1 % apart: the cost is not
  // convex in q. The twin, with the same backend, must reach the same one.)
  auto more = small;
  more.push_back("solver.backend=ipopt");
  auto twin = toolTask(kAutomatic, more);
  const auto result = pemo::tasks::solveTask(twin, twin.spec.solverOptions, log);
  ASSERT_TRUE(result.success(twin.spec.verify.tolerance)) << result.solve.message;
  EXPECT_LE(relative(result.cost, ipopt), 1e-9) << result.cost << " vs " << ipopt;
}

}  // namespace
