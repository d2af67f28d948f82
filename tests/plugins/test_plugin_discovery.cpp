// Discovery: a bare name is searched in the documented order, a path is taken as given, and the
// listing shows every plugin file found, broken ones with their error.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "pemo/tasks/cost_plugin.hpp"

namespace fs = std::filesystem;

namespace {

using pemo::tasks::findCostPlugin;
using pemo::tasks::PluginSearchPaths;

// A scratch folder tree, removed afterwards; PEMO_PLUGIN_PATH is restored too.
class PluginDiscovery : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("pemo_plugin_discovery_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    if (const char* env = std::getenv("PEMO_PLUGIN_PATH")) savedEnv_ = env;
    hadEnv_ = std::getenv("PEMO_PLUGIN_PATH") != nullptr;
  }
  void TearDown() override {
    if (hadEnv_)
      ::setenv("PEMO_PLUGIN_PATH", savedEnv_.c_str(), 1);
    else
      ::unsetenv("PEMO_PLUGIN_PATH");
    fs::remove_all(root_);
  }

  std::string dir(const std::string& name) {
    const fs::path d = root_ / name;
    fs::create_directories(d);
    return d.string();
  }
  // Puts a copy of a real plugin into @p folder as pemo_cost_<as>.so.
  std::string install(const std::string& folder, const std::string& as,
                      const std::string& source = std::string(PEMO_TEST_PLUGIN_DIR) +
                                                  "/pemo_cost_time_optimal.so") {
    const fs::path to = fs::path(folder) / ("pemo_cost_" + as + ".so");
    fs::copy_file(source, to, fs::copy_options::overwrite_existing);
    return to.string();
  }
  // Every source searched, each a scratch folder, none of pemo's own.
  PluginSearchPaths isolated() {
    PluginSearchPaths p;
    p.problemDir = dir("problem");
    p.extraDirs = {dir("extra1"), dir("extra2")};
    ::setenv("PEMO_PLUGIN_PATH", (":" + dir("env1") + "::" + dir("env2") + ":").c_str(), 1);
    p.buildTreeDir = dir("build");
    p.installDirs = std::vector<std::string>{dir("install")};
    return p;
  }

  fs::path root_;
  std::string savedEnv_;
  bool hadEnv_ = false;
};

TEST_F(PluginDiscovery, BareNameFollowsTheSearchOrder) {
  const PluginSearchPaths paths = isolated();
  const std::vector<std::string> order = {"problem", "extra1", "extra2", "env1",
                                          "env2",    "build",  "install"};
  std::vector<std::string> files;
  for (const auto& folder : order) files.push_back(install(dir(folder), "probe"));
  for (const auto& file : files) {
    const auto found = findCostPlugin("probe", paths);
    ASSERT_TRUE(found.has_value());
    EXPECT_EQ(*found, file);
    fs::remove(file);
  }
  EXPECT_FALSE(findCostPlugin("probe", paths).has_value());
}

TEST_F(PluginDiscovery, SearchDirsSkipMissingAndDuplicateFolders) {
  PluginSearchPaths paths = isolated();
  paths.extraDirs = {(root_ / "missing").string(), paths.problemDir + "/.",
                     dir("extra1") + "/../extra1"};
  ::unsetenv("PEMO_PLUGIN_PATH");
  const auto dirs = pemo::tasks::costPluginSearchDirs(paths);
  const std::vector<std::string> expected = {paths.problemDir, dir("extra1") + "/../extra1",
                                             dir("build"), dir("install")};
  EXPECT_EQ(dirs, expected);
}

TEST_F(PluginDiscovery, EnvironmentCanBeIgnored) {
  PluginSearchPaths paths = isolated();
  install(dir("env1"), "probe");
  EXPECT_TRUE(findCostPlugin("probe", paths).has_value());
  paths.useEnvironment = false;
  EXPECT_FALSE(findCostPlugin("probe", paths).has_value());
}

TEST_F(PluginDiscovery, PathsAreTakenAsGiven) {
  const PluginSearchPaths paths = isolated();
  install(dir("extra1"), "probe");  // a bare name would find this one; paths must not
  EXPECT_EQ(*findCostPlugin("sub/pemo_cost_probe.so", paths),
            paths.problemDir + "/sub/pemo_cost_probe.so");
  EXPECT_EQ(*findCostPlugin("mine.so", paths), paths.problemDir + "/mine.so");
  EXPECT_EQ(*findCostPlugin("/abs/olute.so", paths), "/abs/olute.so");
  PluginSearchPaths noProblem = paths;
  noProblem.problemDir.clear();
  EXPECT_EQ(*findCostPlugin("rel/x.so", noProblem), "rel/x.so");
  EXPECT_TRUE(pemo::tasks::isCostPluginPath("a/b"));
  EXPECT_TRUE(pemo::tasks::isCostPluginPath("b.so"));
  EXPECT_FALSE(pemo::tasks::isCostPluginPath("joint_load"));
  EXPECT_FALSE(findCostPlugin("", paths).has_value());
}

TEST_F(PluginDiscovery, DefaultsFindTheBuildTreePlugins) {
  PluginSearchPaths paths;
  paths.useEnvironment = false;
  const auto dirs = pemo::tasks::costPluginSearchDirs(paths);
  ASSERT_FALSE(dirs.empty());
  EXPECT_EQ(fs::canonical(dirs.front()), fs::canonical(PEMO_TEST_PLUGIN_DIR));
  for (const char* name : {"time_optimal", "joint_load", "vertical_torque"}) {
    const auto found = findCostPlugin(name, paths);
    ASSERT_TRUE(found.has_value()) << name;
    EXPECT_EQ(fs::canonical(*found), fs::canonical(fs::path(PEMO_TEST_PLUGIN_DIR) /
                                                   ("pemo_cost_" + std::string(name) + ".so")));
  }
}

TEST_F(PluginDiscovery, ListingShowsGoodBrokenAndShadowedPlugins) {
  PluginSearchPaths paths = isolated();
  ::unsetenv("PEMO_PLUGIN_PATH");
  const std::string bad = PEMO_TEST_BAD_PLUGIN_DIR;
  const std::string good = install(paths.problemDir, "time_optimal");
  install(paths.problemDir, "test_abi_version", bad + "/pemo_cost_test_abi_version.so");
  install(paths.problemDir, "test_not_a_library", bad + "/pemo_cost_test_not_a_library.so");
  const std::string shadowed = install(dir("extra1"), "time_optimal");
  fs::copy_file(good, fs::path(paths.problemDir) / "unrelated.so");  // not a pemo_cost_ file

  const auto list = pemo::tasks::listCostPlugins(paths);
  ASSERT_EQ(list.size(), 4u);
  // Sorted by file name within a folder, folders in search order.
  EXPECT_EQ(list[0].name, "test_abi_version");
  EXPECT_FALSE(list[0].ok);
  EXPECT_NE(list[0].status.find("ABI version 3, pemo uses 2"), std::string::npos) << list[0].status;
  EXPECT_EQ(list[0].status.find(list[0].path), std::string::npos) << "path repeated in status";
  EXPECT_EQ(list[1].name, "test_not_a_library");
  EXPECT_FALSE(list[1].ok);
  EXPECT_NE(list[1].status.find("cannot load"), std::string::npos) << list[1].status;
  EXPECT_EQ(list[2].name, "time_optimal");
  EXPECT_EQ(list[2].path, good);
  EXPECT_TRUE(list[2].ok);
  EXPECT_EQ(list[2].status, "ok");
  EXPECT_EQ(list[2].version, "1.0.0");
  EXPECT_FALSE(list[2].shadowed);
  EXPECT_EQ(list[3].path, shadowed);
  EXPECT_TRUE(list[3].ok);
  EXPECT_TRUE(list[3].shadowed);
}

}  // namespace
