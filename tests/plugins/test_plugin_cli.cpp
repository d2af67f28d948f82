// `pemo plugins` as a user runs it: lists the bundled costs from the build tree and a broken
// plugin with its reason, and exits 0.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <string>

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
  EXPECT_NE(r.out.find("cost plugin ABI version 2, pemo uses 1"), std::string::npos) << r.out;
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
      EXPECT_NE(item.at("build_fingerprint").get<std::string>().find("abi=1"), std::string::npos);
    }
  }
  EXPECT_TRUE(sawBroken) << r.out;
  EXPECT_TRUE(sawJointLoad) << r.out;
}

}  // namespace
