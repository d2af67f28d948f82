#include <gtest/gtest.h>

#include "pemo/core/version.hpp"
#include "run_command.hpp"

namespace {

using pemo::test::lineCount;
using pemo::test::runPemo;

TEST(CliBasics, VersionPrintsTheProjectVersion) {
  const auto r = runPemo({"--version"});
  EXPECT_EQ(r.exitStatus, 0);
  EXPECT_NE(r.out.find(PEMO_VERSION_STRING), std::string::npos) << r.out;
}

TEST(CliBasics, HelpListsOptionsAndSucceeds) {
  const auto r = runPemo({"--help"});
  EXPECT_EQ(r.exitStatus, 0);
  EXPECT_NE(r.out.find("--quiet"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--plugin-path"), std::string::npos) << r.out;
}

TEST(CliBasics, UnknownSubcommandExitsTwoWithOneLine) {
  const auto r = runPemo({"frobnicate"});
  EXPECT_EQ(r.exitStatus, 2);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("frobnicate"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(CliBasics, UnknownOptionExitsTwoWithOneLine) {
  const auto r = runPemo({"--no-such-option"});
  EXPECT_EQ(r.exitStatus, 2);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--no-such-option"), std::string::npos) << r.err;
}

TEST(CliBasics, AMissingPluginPathIsAWarningNamingIt) {
  const auto r = runPemo({"--plugin-path", "/no/such/pemo_plugins", "plugins"});
  EXPECT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_NE(r.err.find("warning: --plugin-path /no/such/pemo_plugins: no such folder"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(runPemo({"--plugin-path", "/tmp", "plugins"}).err.find("warning"), std::string::npos);
}

TEST(CliBasics, NoSubcommandPrintsUsageAndExitsTwo) {
  const auto r = runPemo({});
  EXPECT_EQ(r.exitStatus, 2);
  EXPECT_NE(r.err.find("Usage"), std::string::npos) << r.err;
}

}  // namespace
