// `pemo solve` on invalid input: exit 2, one line naming what is wrong, and nothing written.

#include <gtest/gtest.h>

#include <filesystem>

#include "pemo/core/atomic_file.hpp"
#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;
using pemo::test::lineCount;
using pemo::test::runPemo;

class CliSolveErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("pemo_cli_solve_errors_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  // Runs in the empty folder `dir` (so the default out/<name> would land there) and checks the
  // contract for invalid input.
  void expectInvalid(const std::vector<std::string>& args, const std::string& mentioned) {
    const auto r = runPemo(args, dir.string());
    EXPECT_EQ(r.exitStatus, 2) << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(mentioned), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    std::vector<std::string> left;
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.path().filename() != "problem.yaml") left.push_back(entry.path().string());
    EXPECT_TRUE(left.empty()) << "left behind: " << left.front();
  }

  std::string example(const std::string& name) const {
    return (fs::path(PEMO_SOURCE_DIR) / "examples" / "humanoid_arm" / (name + ".yaml")).string();
  }

  fs::path dir;
};

TEST_F(CliSolveErrors, MissingProblemFile) {
  expectInvalid({"solve", "no_such_problem.yaml"}, "no_such_problem.yaml");
}

TEST_F(CliSolveErrors, BadYaml) {
  pemo::writeFileAtomically((dir / "problem.yaml").string(), "name: [unclosed\nmodel: {urdf: x\n");
  expectInvalid({"solve", "problem.yaml"}, "problem.yaml");
}

// The task-space keys of examples/robots/ur5_pose.yaml broken one at a time.
std::string ur5Pose() {
  return (fs::path(PEMO_SOURCE_DIR) / "examples" / "robots" / "ur5_pose.yaml").string();
}

TEST_F(CliSolveErrors, GoalPoseOfAnUnknownLink) {
  expectInvalid({"solve", ur5Pose(), "--set", "goal.link=no_such_link"}, "goal.link");
}

TEST_F(CliSolveErrors, GoalPoseOutOfReach) {
  expectInvalid({"solve", ur5Pose(), "--set", "goal.position=[3, 0, 0.4]"}, "goal.position");
}

TEST_F(CliSolveErrors, ViaTimeOutsideTheOpenInterval) {
  expectInvalid({"solve", ur5Pose(), "--set",
                 "via_points=[{link: tool0, position: [0.5, 0.52, 0.55], time: 1.0}]"},
                "via_points[0].time");
}

TEST_F(CliSolveErrors, FreeViaTimeWithoutRoomBetweenItsNeighbours) {
  expectInvalid({"solve", ur5Pose(), "--set",
                 "via_points=[{link: tool0, position: [0.5, 0.52, 0.55], time: 0.5}, "
                 "{q: {elbow_joint: 0.5}}, {q: {elbow_joint: 0.6}, time: 0.51}]"},
                "via_points[1]");
}

TEST_F(CliSolveErrors, StartPoseOfAnUnknownLink) {
  expectInvalid(
      {"solve", ur5Pose(), "--set", "start={link: no_such_link, position: [0.5, 0.1, 0.45]}"},
      "start.link");
}

TEST_F(CliSolveErrors, StartPoseOutOfReach) {
  expectInvalid({"solve", ur5Pose(), "--set", "start={link: tool0, position: [3, 0, 0.4]}"},
                "start.position");
}

TEST_F(CliSolveErrors, JointViaPointOfAnUnknownJoint) {
  expectInvalid({"solve", ur5Pose(), "--set", "via_points=[{q: {no_such_joint: 0.5}, time: 0.5}]"},
                "via_points[0].q.no_such_joint");
}

TEST_F(CliSolveErrors, JointViaPointOutsideTheLimits) {
  expectInvalid({"solve", ur5Pose(), "--set", "via_points=[{q: {elbow_joint: 9}, time: 0.5}]"},
                "via_points[0].q");
}

TEST_F(CliSolveErrors, WorkspaceStartOutside) {
  expectInvalid({"solve", ur5Pose(), "--set",
                 "workspace=[{link: tool0, plane: {point: [0, 0, 0.6], normal: [0, 0, 1]}}]"},
                "workspace[0]");
}

TEST_F(CliSolveErrors, UnknownBackend) {
  expectInvalid({"solve", example("joint_load"), "--solver", "no_such_backend"}, "no_such_backend");
}

TEST_F(CliSolveErrors, UnknownBackendWithAnExplicitOutputFolder) {
  expectInvalid({"solve", example("joint_load"), "--solver", "no_such_backend", "--out",
                 (dir / "result").string()},
                "no_such_backend");
}

TEST_F(CliSolveErrors, UnknownPlugin) {
  expectInvalid({"solve", example("joint_load"), "--set", "cost.plugin=no_such_cost"},
                "no_such_cost");
}

TEST_F(CliSolveErrors, UnknownOverrideKey) {
  expectInvalid({"solve", example("joint_load"), "--set", "trajectory.no_such_key=3"},
                "no_such_key");
}

TEST_F(CliSolveErrors, QuietPrintsNothingAndOverridesApply) {
  // A cheap variant of the problem; whatever the solver does, quiet means silent.
  const auto out = dir / "result";
  const auto r =
      runPemo({"-q", "solve", example("joint_load"), "--set", "trajectory.samples=20", "--set",
               "verify.refine=false", "--solver", "ipopt", "--out", out.string()},
              dir.string());
  EXPECT_TRUE(r.exitStatus == 0 || r.exitStatus == 1) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  const auto summary = pemo::readTextFile((out / "summary.json").string());
  EXPECT_NE(summary.find("\"samples\": 20"), std::string::npos);
  EXPECT_NE(summary.find("\"solver\": \"ipopt\""), std::string::npos);
}

}  // namespace
