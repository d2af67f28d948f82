// The derivative check (cost_check.hpp) on the paper arm's problem: it names the quantity of a
// plugin with one flipped sign and passes every bundled plugin, second derivatives included.
#include <gtest/gtest.h>

#include <string>

#include "pemo/tasks/cost_check.hpp"
#include "pemo/tasks/task.hpp"

namespace {

using pemo::tasks::CostCheck;

pemo::tasks::Task paperTask(const std::string& pluginPath) {
  return pemo::tasks::loadTask(
      std::string(PEMO_SOURCE_DIR) + "/examples/humanoid_arm/joint_load.yaml",
      {"cost.plugin=" + pluginPath, "cost.parameters={}"});
}

const pemo::tasks::QuantityCheck& quantity(const CostCheck& check, const std::string& name) {
  for (const auto& q : check.quantities)
    if (q.quantity == name) return q;
  throw std::runtime_error("no quantity " + name);
}

TEST(CostCheck, NamesTheFlippedSign) {
  auto task = paperTask(std::string(PEMO_TEST_BAD_PLUGIN_DIR) + "/pemo_cost_test_flipped_sign.so");
  const auto check = pemo::tasks::checkCostDerivatives(task.model, task.spec, *task.cost);
  ASSERT_NE(check.failure(), nullptr);
  EXPECT_EQ(check.failure()->quantity, "dL/dqd");
  // A flipped sign is off by twice the derivative: relative error 2.
  EXPECT_NEAR(check.failure()->worst, 2.0, 1e-6);
  EXPECT_LE(quantity(check, "dL/dtau").worst, check.tolerance);
  EXPECT_EQ(quantity(check, "dL/dq").worst, 0.0);
}

TEST(CostCheck, PassesEveryBundledPlugin) {
  for (const char* name : {"time_optimal", "joint_load", "vertical_torque"}) {
    auto task = paperTask(std::string(PEMO_TEST_PLUGIN_DIR) + "/pemo_cost_" + name + ".so");
    const auto check = pemo::tasks::checkCostDerivatives(task.model, task.spec, *task.cost);
    EXPECT_EQ(check.failure(), nullptr) << name << ":\n" << pemo::tasks::formatCostCheck(check);
    EXPECT_FALSE(check.quantities.empty()) << name;
  }
}

TEST(CostCheck, ChecksSuppliedSecondDerivatives) {
  auto task = paperTask(std::string(PEMO_TEST_PLUGIN_DIR) + "/pemo_cost_joint_load.so");
  const auto check = pemo::tasks::checkCostDerivatives(task.model, task.spec, *task.cost);
  // joint_load supplies its Hessian; its wrench rows are 2 W, compared with differences of
  // the gradient.
  EXPECT_LE(quantity(check, "d2L/dwrench dz").worst, check.tolerance);
  EXPECT_EQ(check.failure(), nullptr) << pemo::tasks::formatCostCheck(check);
}

}  // namespace
