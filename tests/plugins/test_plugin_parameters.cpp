// Declared parameters (ABI 2): a problem file's cost.parameters checked against them with the
// file's line and key, defaults filled in; and the joint limits in force in every sample.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "pemo/core/error.hpp"
#include "pemo/tasks/task.hpp"

namespace {

const std::string kExamples = std::string(PEMO_SOURCE_DIR) + "/examples/humanoid_arm";

// The paper's joint-load problem with `parameters` as its last lines (from line 8 on).
std::string writeProblem(const std::string& name, const std::string& parameters) {
  const auto path = std::filesystem::path(::testing::TempDir()) / (name + ".yaml");
  std::ofstream(path) << "model: {urdf: " << kExamples << "/humanoid_arm.urdf}\n"
                      << "trajectory: {final_time: 2.0, samples: 20}\n"
                      << "start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}\n"
                      << "goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4}\n"
                      << "limits: {elbow: {effort: 100}}\n"
                      << "cost:\n"
                      << "  plugin: joint_load\n"
                      << parameters;
  return path.string();
}

std::string inputError(const std::string& path) {
  try {
    pemo::tasks::loadTask(path);
  } catch (const pemo::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << path;
  return "";
}

TEST(CostParameters, UnknownKeyNamesFileLineAndKey) {
  const auto path =
      writeProblem("misspelled", "  parameters:\n    joint: elbow\n    wieghts: [1]\n");
  EXPECT_EQ(inputError(path), path +
                                  ":10: cost.parameters.wieghts: unknown parameter of cost "
                                  "plugin 'joint_load' (known: joint, weights)");
}

TEST(CostParameters, WrongTypeNamesTheKey) {
  const auto path = writeProblem("wrong_type", "  parameters:\n    weights: 3\n");
  const auto message = inputError(path);
  EXPECT_EQ(message.rfind(path + ":9: cost.parameters.weights: expected a list of numbers (", 0),
            0u)
      << message;
}

TEST(CostParameters, DefaultsAreFilledIn) {
  const auto task =
      pemo::tasks::loadTask(writeProblem("defaults", "  parameters: {joint: elbow}\n"));
  const auto params = nlohmann::json::parse(task.spec.cost.parametersJson);
  EXPECT_EQ(params.at("joint"), "elbow");
  EXPECT_EQ(params.at("weights"), nlohmann::json({1, 1, 1, 1, 1, 1, 1}));
  // "null" defaults stay the plugin's to derive.
  const auto none = pemo::tasks::loadTask(writeProblem("no_params", ""));
  EXPECT_EQ(nlohmann::json::parse(none.spec.cost.parametersJson),
            nlohmann::json({{"weights", {1, 1, 1, 1, 1, 1, 1}}}));
}

TEST(CostParameters, SampleCarriesTheLimitsInForce) {
  const std::string plugin =
      std::string(PEMO_TEST_BAD_PLUGIN_DIR) + "/pemo_cost_test_effort_power_hand.so";
  auto task = pemo::tasks::loadTask(writeProblem("limits", ""),
                                    {"cost.plugin=" + plugin, "cost.parameters={}"});
  // The URDF's effort limits but for the elbow's, which the problem file sets to 100 N m.
  const auto& limits = task.cost->limits();
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(limits.effort[j], task.spec.limits.effort[j]) << j;
    EXPECT_EQ(limits.velocity[j], task.spec.limits.velocity[j]) << j;
    EXPECT_EQ(limits.position_lower[j], task.spec.limits.lower[j]) << j;
    EXPECT_EQ(limits.position_upper[j], task.spec.limits.upper[j]) << j;
  }
  EXPECT_EQ(limits.effort[2], 100.0);
  auto sample = task.cost->makeSample();
  sample.tau.setOnes();
  auto grad = task.cost->makeGradient();
  const auto& e = task.spec.limits.effort;
  EXPECT_DOUBLE_EQ(task.cost->running(sample, grad),
                   1 / (e[0] * e[0]) + 1 / (e[1] * e[1]) + 1 / (100.0 * 100.0));
}

}  // namespace
