// Replays every committed fuzz finding (tests/fuzz/regressions/<target>/) through the entry
// point of its fuzz target, and checks that the seeds reach the code behind the parsers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "fuzz_entry.hpp"

namespace {

namespace fs = std::filesystem;
using pemo::fuzz::Outcome;
using Entry = Outcome (*)(const std::uint8_t*, std::size_t);

std::vector<std::uint8_t> bytesOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> filesIn(const fs::path& folder) {
  std::vector<fs::path> files;
  if (!fs::is_directory(folder)) return files;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

Outcome feed(Entry entry, const fs::path& file) {
  const std::vector<std::uint8_t> bytes = bytesOf(file);
  return entry(bytes.data(), bytes.size());
}

struct Finding {
  std::string target;
  Entry entry;
  fs::path file;
};

void PrintTo(const Finding& finding, std::ostream* out) {
  *out << finding.file;
}

// Every committed finding, one test each; a target without findings has no test.
std::vector<Finding> committedFindings() {
  std::vector<Finding> findings;
  const fs::path root = fs::path(PEMO_SOURCE_DIR) / "tests/fuzz/regressions";
  const std::pair<const char*, Entry> targets[] = {
      {"urdf", pemo::fuzz::fuzzUrdfOnce}, {"problem_file", pemo::fuzz::fuzzProblemFileOnce}};
  for (const auto& [target, entry] : targets) {
    for (const auto& file : filesIn(root / target)) findings.push_back({target, entry, file});
  }
  return findings;
}

std::string findingName(const ::testing::TestParamInfo<Finding>& info) {
  std::string name = info.param.target + "_" + info.param.file.stem().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

class FuzzRegressions : public ::testing::TestWithParam<Finding> {};

// A finding is fixed when its input runs to an accepted or a pemo::Error rejection: the entry
// point swallows only pemo::Error, so anything else escapes here (or crashes the test).
TEST_P(FuzzRegressions, RunsToAcceptanceOrAPemoError) {
  EXPECT_NO_THROW(feed(GetParam().entry, GetParam().file));
}

INSTANTIATE_TEST_SUITE_P(Committed, FuzzRegressions, ::testing::ValuesIn(committedFindings()),
                         findingName);

// If the seeds were rejected, the fuzzer would start at the parsers' error paths and hardly
// ever reach model building, dynamics or the problem checks.
TEST(FuzzSeeds, ExampleUrdfsReachTheDynamics) {
  const fs::path source(PEMO_SOURCE_DIR);
  for (const auto& file : {source / "examples/humanoid_arm/humanoid_arm.urdf",
                           source / "tests/multibody/urdf/geared_arm.urdf"}) {
    SCOPED_TRACE(file.string());
    EXPECT_EQ(feed(pemo::fuzz::fuzzUrdfOnce, file), Outcome::Accepted);
  }
}

TEST(FuzzSeeds, SharedRobotsReachTheDynamicsExceptPandasMimicFinger) {
  const fs::path robots(PEMO_ROBOTS_DIR);
  for (const char* name : {"ur5_robot", "talos_left_arm", "romeo_small", "double_pendulum"}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(feed(pemo::fuzz::fuzzUrdfOnce, robots / (std::string(name) + ".urdf")),
              Outcome::Accepted);
  }
  // Its active mimic joint must be locked, which the fuzz target's fixed options do not do.
  EXPECT_EQ(feed(pemo::fuzz::fuzzUrdfOnce, robots / "panda.urdf"), Outcome::Rejected);
}

TEST(FuzzSeeds, ExampleProblemFilesParse) {
  const fs::path source(PEMO_SOURCE_DIR);
  std::vector<fs::path> files = filesIn(source / "tests/fuzz/corpus/problem_file");
  for (const char* name : {"joint_load.yaml", "time_optimal.yaml", "vertical_torque.yaml"})
    files.push_back(source / "examples/humanoid_arm" / name);
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    EXPECT_EQ(feed(pemo::fuzz::fuzzProblemFileOnce, file), Outcome::Accepted);
  }
}

TEST(FuzzSeeds, GarbageIsRejectedNotThrown) {
  const std::string junk = "<robot name='r'><link name='a'/><joint";
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(junk.data());
  EXPECT_EQ(pemo::fuzz::fuzzUrdfOnce(bytes, junk.size()), Outcome::Rejected);
  EXPECT_EQ(pemo::fuzz::fuzzProblemFileOnce(bytes, junk.size()), Outcome::Rejected);
}

}  // namespace
