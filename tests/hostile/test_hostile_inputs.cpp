// Every hostile input of manifest.txt through the real `pemo` binary: exit 2, one line on
// stderr naming the file and the offending element, nothing on stdout, no files.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "hostile_generators.hpp"
#include "hostile_manifest.hpp"
#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;
using pemo::test::HostileCase;
using pemo::test::lineCount;
using pemo::test::runPemo;

const fs::path kHostileDir = PEMO_HOSTILE_DIR;

std::vector<HostileCase> manifestCases() {
  return pemo::test::readHostileManifest((kHostileDir / "manifest.txt").string());
}

std::string substitute(std::string arg, const std::string& key, const std::string& value) {
  for (auto at = arg.find(key); at != std::string::npos; at = arg.find(key, at + value.size()))
    arg.replace(at, key.size(), value);
  return arg;
}

class HostileInputs : public ::testing::TestWithParam<HostileCase> {};

TEST_P(HostileInputs, ExitTwoWithOneLineNamingTheFileAndNoOutput) {
  const HostileCase& c = GetParam();
  const std::string file =
      c.generated ? pemo::test::generateHostileInput(c.file, PEMO_HOSTILE_GENERATED_DIR)
                  : (kHostileDir / c.file).string();
  ASSERT_TRUE(fs::exists(file)) << file;
  // An empty folder to run in: a default out/<name> or any stray file would show up here.
  const fs::path work =
      fs::temp_directory_path() / ("pemo_hostile_" + std::to_string(::getpid()) + "_" + c.name);
  fs::remove_all(work);
  fs::create_directories(work);
  const fs::path out = work / "out";
  std::vector<std::string> args;
  for (const auto& arg : c.args)
    args.push_back(substitute(substitute(substitute(arg, "{file}", file), "{out}", out.string()),
                              "{bad_plugins}", PEMO_TEST_BAD_PLUGIN_DIR));

  const auto r = runPemo(args, work.string());
  EXPECT_EQ(r.exitStatus, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(fs::path(file).filename().string()), std::string::npos)
      << "does not name the file: " << r.err;
  EXPECT_NE(r.err.find(c.expected), std::string::npos)
      << "expected '" << c.expected << "' in " << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::is_empty(work)) << "files left in " << work;
  fs::remove_all(work);
  if (c.generated) fs::remove(file);
}

INSTANTIATE_TEST_SUITE_P(Manifest, HostileInputs, ::testing::ValuesIn(manifestCases()),
                         [](const ::testing::TestParamInfo<HostileCase>& info) {
                           return info.param.name;
                         });

// A file added to urdf/ or problem/ but not to the table would never be run.
TEST(HostileManifest, ListsEveryInputFile) {
  std::set<std::string> listed;
  for (const auto& c : manifestCases())
    if (!c.generated) listed.insert(c.file);
  for (const char* folder : {"urdf", "problem"}) {
    for (const auto& entry : fs::directory_iterator(kHostileDir / folder)) {
      const std::string relative = std::string(folder) + "/" + entry.path().filename().string();
      const std::string ext = entry.path().extension().string();
      if (ext == ".urdf" || ext == ".yaml") {
        EXPECT_EQ(listed.count(relative), 1u) << relative << " is not in manifest.txt";
      }
    }
  }
}

}  // namespace
