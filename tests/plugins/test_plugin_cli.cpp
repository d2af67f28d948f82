// `pemo plugins` as a user runs it: lists the bundled costs from the build tree and a broken
// plugin with its reason, and exits 0; `pemo plugins check` and `solver.derivatives: check`.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "pemo/core/atomic_file.hpp"
#include "run_command.hpp"

namespace {

using pemo::test::runPemo;

TEST(PluginCli, ListsTheBundledCosts) {
  const auto r = runPemo({"plugins"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_NE(r.out.find("NAME"), std::string::npos) << r.out;
  for (const char* name : {"time_optimal", "joint_load", "vertical_torque"}) {
    const std::regex line(std::string(name) + " +1\\.0\\.0 +ok +/.*pemo_cost_" + name + "\\.so");
    EXPECT_TRUE(std::regex_search(r.out, line)) << name << " not listed as ok:\n" << r.out;
  }
}

TEST(PluginCli, BrokenPluginIsListedWithItsReason) {
  const auto r = runPemo({"--plugin-path", PEMO_TEST_BAD_PLUGIN_DIR, "plugins"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("test_abi_version +- +error +/"))) << r.out;
  EXPECT_NE(r.out.find("cost plugin ABI version 3, pemo uses 2"), std::string::npos) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("test_misbehaving +0\\.0\\.1 +ok"))) << r.out;
}

TEST(PluginCli, JsonListing) {
  const auto r = runPemo({"--plugin-path", PEMO_TEST_BAD_PLUGIN_DIR, "plugins", "--json"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  const auto list = nlohmann::json::parse(r.out);
  ASSERT_TRUE(list.is_array());
  bool sawBroken = false, sawJointLoad = false;
  for (const auto& item : list) {
    if (item.at("name") == "test_no_entry") {
      sawBroken = true;
      EXPECT_FALSE(item.at("ok").get<bool>());
      EXPECT_EQ(item.at("abi"), "error");
      EXPECT_NE(item.at("status").get<std::string>().find("no pemo_cost_plugin_entry"),
                std::string::npos);
    }
    if (item.at("name") == "joint_load") {
      sawJointLoad = true;
      EXPECT_EQ(item.at("abi"), "ok");
      EXPECT_EQ(item.at("version"), "1.0.0");
      EXPECT_NE(item.at("build_fingerprint").get<std::string>().find("abi=2"), std::string::npos);
    }
  }
  EXPECT_TRUE(sawBroken) << r.out;
  EXPECT_TRUE(sawJointLoad) << r.out;
}

const std::string kPaperProblem =
    std::string(PEMO_SOURCE_DIR) + "/examples/humanoid_arm/joint_load.yaml";

TEST(PluginCli, CheckNamesTheFlippedQuantity) {
  const auto r = runPemo({"--plugin-path", PEMO_TEST_BAD_PLUGIN_DIR, "plugins", "check",
                          "test_flipped_sign", "--problem", kPaperProblem});
  EXPECT_EQ(r.exitStatus, 1) << r.out << r.err;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("dL/dqd +2\\.000e\\+00 .* MISMATCH"))) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("dL/dtau +[0-9.e+-]+ .* ok"))) << r.out;
  EXPECT_NE(r.err.find("dL/dqd does not match central differences"), std::string::npos) << r.err;
}

TEST(PluginCli, CheckPassesTheBundledPlugins) {
  for (const char* name : {"time_optimal", "joint_load", "vertical_torque"}) {
    const auto r = runPemo({"plugins", "check", name, "--problem", kPaperProblem});
    EXPECT_EQ(r.exitStatus, 0) << name << "\n" << r.out << r.err;
    EXPECT_EQ(r.out.find("MISMATCH"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("dL/dtau"), std::string::npos) << r.out;
  }
}

TEST(PluginCli, SolveWithDerivativeCheckStopsOnAMismatch) {
  const auto r =
      runPemo({"--plugin-path", PEMO_TEST_BAD_PLUGIN_DIR, "solve", kPaperProblem, "--out",
               ::testing::TempDir() + "/flipped_solve", "--set", "cost.plugin=test_flipped_sign",
               "cost.parameters={}", "solver.derivatives=check"});
  EXPECT_EQ(r.exitStatus, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("dL/dqd does not match"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("solving"), std::string::npos) << "solved after a failed check:\n" << r.err;
}

TEST(PluginCli, JsonListsDeclaredParameters) {
  const auto r = runPemo({"--plugin-path", PEMO_TEST_BAD_PLUGIN_DIR, "plugins", "--json"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  for (const auto& item : nlohmann::json::parse(r.out)) {
    if (item.at("name") == "joint_load") {
      EXPECT_EQ(item.at("abi_version"), 2);
      const auto& params = item.at("parameters");
      ASSERT_EQ(params.size(), 2u) << params;
      EXPECT_EQ(params[0].at("name"), "joint");
      EXPECT_EQ(params[0].at("type"), "string");
      EXPECT_EQ(params[0].at("required"), false);
      EXPECT_TRUE(params[0].at("default").is_null());
      EXPECT_EQ(params[1].at("name"), "weights");
      EXPECT_EQ(params[1].at("type"), "numbers");
      EXPECT_EQ(params[1].at("default"), nlohmann::json({1, 1, 1, 1, 1, 1, 1}));
      EXPECT_FALSE(params[1].at("doc").get<std::string>().empty());
    }
    if (item.at("name") == "time_optimal") {
      EXPECT_EQ(item.at("parameters"), nlohmann::json::array());
    }
    // ABI 1 plugins declare nothing.
    if (item.at("name") == "test_abi_v1") {
      EXPECT_EQ(item.at("abi_version"), 1);
      EXPECT_TRUE(item.at("parameters").is_null());
    }
  }
}

TEST(PluginCli, MisspelledParameterIsInvalidInput) {
  const auto r = runPemo({"solve", kPaperProblem, "--out", ::testing::TempDir() + "/misspelled",
                          "--set", "cost.parameters.jiont=elbow"});
  EXPECT_EQ(r.exitStatus, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(": cost.parameters.jiont: unknown parameter of cost plugin 'joint_load' "
                       "(known: joint, weights)"),
            std::string::npos)
      << r.err;
}

// ABI 1 plugins, of both layouts, and ABI 2 ones from before the link kinematics still load
// and solve, with Ipopt's exact Hessian: from the plugin's own second derivatives or, without
// them, from differences of its gradient.
TEST(PluginCli, EarlierLayoutsStillSolve) {
  for (const char* plugin : {"test_abi_v1", "test_abi_v1_hessian", "test_abi_v2"}) {
    const auto r = runPemo({"--plugin-path", PEMO_TEST_BAD_PLUGIN_DIR, "solve", kPaperProblem,
                            "--solver", "ipopt", "--out", ::testing::TempDir() + "/" + plugin,
                            "--set", std::string("cost.plugin=") + plugin, "cost.parameters={}",
                            "trajectory.samples=30"});
    EXPECT_EQ(r.exitStatus, 0) << plugin << "\n" << r.out << r.err;
  }
}

const std::string kToolProblem =
    std::string(PEMO_SOURCE_DIR) + "/examples/robots/ur5_tool_acceleration.yaml";

// The link-kinematics costs: the shipped example and its automatic-derivative twin pass the
// check, their derivatives in the link quantities included.
TEST(PluginCli, CheckPassesTheLinkCosts) {
  for (const char* name : {"tool_acceleration", "test_tool_acceleration_autodiff"}) {
    const auto r =
        runPemo({"--plugin-path", PEMO_TEST_BAD_PLUGIN_DIR, "plugins", "check", name, "--problem",
                 kToolProblem, "--set", "cost.parameters={link: tool0, offset: [0, 0.02, 0.1]}"});
    EXPECT_EQ(r.exitStatus, 0) << name << "\n" << r.out << r.err;
    EXPECT_EQ(r.out.find("MISMATCH"), std::string::npos) << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("dL/dlink +[0-9.e+-]+ .* ok"))) << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("d2L/dlink dz +[0-9.e+-]+ .* ok"))) << r.out;
  }
}

// A link the model does not have is the problem file's error, at the parameter that named it.
TEST(PluginCli, UnknownLinkIsInvalidInputAtItsParameter) {
  const std::string file = ::testing::TempDir() + "/unknown_link.yaml";
  std::string text = pemo::readTextFile(kToolProblem);
  const std::string key = "    link: tool0\n";
  const auto at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, key.size(), "    link: tool9\n");
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  // The file lives elsewhere now: its URDF by absolute path.
  const std::string urdf = "../../tests/data/robots/ur5_robot.urdf";
  text.replace(text.find(urdf), urdf.size(),
               std::string(PEMO_SOURCE_DIR) + "/tests/data/robots/ur5_robot.urdf");
  std::ofstream(file) << text;
  const auto r = runPemo({"solve", file, "--out", ::testing::TempDir() + "/unknown_link"});
  EXPECT_EQ(r.exitStatus, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(file + ":" + std::to_string(line) +
                       ": cost.parameters.link: unknown link 'tool9' (links: "),
            std::string::npos)
      << r.err;
}

}  // namespace
