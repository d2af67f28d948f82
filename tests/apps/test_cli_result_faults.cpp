// `pemo solve` under faults (docs/robustness.md, "Writing a result"): a failing write, a
// signal in every phase, concurrent runs into one folder, an address-space limit, a wall-time
// limit. After each, the output folder holds a complete, self-consistent result (every file of
// its manifest with its size, one run id, as many CSV rows as summary.json says) or the
// previous one, and nothing stray lies beside it.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "pemo/core/atomic_file.hpp"
#include "pemo/core/result_stage.hpp"
#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;
using pemo::test::lineCount;
using pemo::test::runPemo;

class CliResultFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    root = fs::temp_directory_path() /
           ("pemo_result_faults_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root);
    fs::create_directories(root);
    out = root / "result";
  }
  void TearDown() override { fs::remove_all(root); }

  // A cheap solve: a few iterations of the paper's joint-load task on a coarse grid.
  std::vector<std::string> solveArgs(const std::vector<std::string>& extra = {}) const {
    std::vector<std::string> args{
        "-q",
        "solve",
        (fs::path(PEMO_SOURCE_DIR) / "examples" / "humanoid_arm" / "joint_load.yaml").string(),
        "--every",
        "0",
        "--set",
        "trajectory.samples=20",
        "--set",
        "verify.refine=false",
        "--set",
        "solver.options.max_iterations=5",
        "--out",
        out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }

  // Checks that `out` is one complete result (plus the user's files `foreign`) and returns its
  // run id.
  std::string completeResult(const std::set<std::string>& foreign = {},
                             std::size_t figures = 5) const {
    std::string runId;
    const auto files = pemo::readResultManifest(out.string(), &runId);
    EXPECT_FALSE(runId.empty()) << "no manifest in " << out;
    std::set<std::string> listed = foreign;
    listed.insert(pemo::ResultStage::kManifest);
    for (const auto& [bytes, name] : files) {
      listed.insert(name);
      std::error_code ec;
      EXPECT_EQ(fs::file_size(out / name, ec), bytes) << name << " " << ec.message();
    }
    for (const auto& entry : fs::recursive_directory_iterator(out)) {
      if (entry.is_regular_file()) {
        EXPECT_TRUE(listed.count(fs::relative(entry.path(), out).string()))
            << "not in the manifest: " << entry.path();
      }
    }
    const auto summary = nlohmann::json::parse(pemo::readTextFile((out / "summary.json").string()));
    EXPECT_EQ(summary.at("run_id").get<std::string>(), runId);
    std::ifstream csv(out / "trajectory.csv");
    int lines = 0;
    for (std::string line; std::getline(csv, line);) ++lines;
    EXPECT_EQ(lines - 1, summary.at("trajectory_csv").at("rows").get<int>());
    for (const auto& svg : summary.at("figures").at("drawn"))
      EXPECT_TRUE(listed.count("figures/" + svg.get<std::string>())) << svg;
    const auto drawn = summary.at("figures").at("drawn").size();
    const auto missing = summary.at("figures").at("missing").size();
    EXPECT_EQ(drawn + missing, figures);
    return runId;
  }

  // The summary of a complete result the watchdog wrote from the last iterate of a solve
  // stuck at its third iteration (PEMO_TEST_STALL_AT=3).
  nlohmann::json stuckAtThirdIterate(std::size_t figures = 5) const {
    completeResult({}, figures);
    auto summary = nlohmann::json::parse(pemo::readTextFile((out / "summary.json").string()));
    EXPECT_EQ(summary.at("status"), "time_limit");
    EXPECT_NE(summary.at("message").get<std::string>().find("the last iterate it reported"),
              std::string::npos)
        << summary.at("message");
    EXPECT_EQ(summary.at("iterations"), 3);
    return summary;
  }

  // Nothing beside the result folder but the folder, its lock file and the test's files `own`.
  void expectNoStrays(const std::set<std::string>& own = {}) const {
    for (const auto& entry : fs::directory_iterator(root)) {
      const auto name = entry.path().filename().string();
      EXPECT_TRUE(name == "result" || name == ".result.lock" || own.count(name))
          << "stray: " << entry.path();
    }
  }

  fs::path root, out;
};

TEST_F(CliResultFaults, AResultIsCompleteAndASecondRunReplacesItWhole) {
  const auto first = runPemo(solveArgs(), root.string());
  ASSERT_TRUE(first.exitStatus == 0 || first.exitStatus == 1) << first.err;
  const auto firstId = completeResult();
  pemo::writeFileAtomically((out / "notes.txt").string(), "mine");  // a user's file
  const auto second = runPemo(solveArgs(), root.string());
  ASSERT_TRUE(second.exitStatus == 0 || second.exitStatus == 1) << second.err;
  EXPECT_NE(completeResult({"notes.txt"}), firstId);
  EXPECT_EQ(pemo::readTextFile((out / "notes.txt").string()), "mine");
  expectNoStrays();
}

// `pemo animate DIR` redraws a file of the result: the manifest follows it (a page of another
// size, here with another title), the run id stays, nothing is left beside it.
TEST_F(CliResultFaults, AnimateKeepsTheManifestTrue) {
  ASSERT_LE(runPemo(solveArgs(), root.string()).exitStatus, 1);
  const auto id = completeResult();
  const auto before = fs::file_size(out / "animation.html");
  auto summary = nlohmann::json::parse(pemo::readTextFile((out / "summary.json").string()));
  summary["problem"] = "a much longer problem name than the example's own, to change the size";
  const std::string text = summary.dump(2);
  pemo::replaceResultFile(out.string(), "summary.json", text);
  EXPECT_EQ(completeResult(), id);
  const auto animated = runPemo({"-q", "animate", out.string()}, root.string());
  ASSERT_EQ(animated.exitStatus, 0) << animated.err;
  EXPECT_NE(fs::file_size(out / "animation.html"), before);
  EXPECT_EQ(completeResult(), id);
  expectNoStrays();
}

// `pemo bench --out D` writes its folder as one result too: a manifest true of D, a new run id
// for a second run, a failing write leaving the previous folder, nothing stray beside it.
TEST_F(CliResultFaults, BenchOutputIsOneResult) {
  const auto problem = root / "cheap.yaml";
  const auto arm = fs::path(PEMO_SOURCE_DIR) / "examples" / "humanoid_arm";
  std::string yaml = pemo::readTextFile((arm / "joint_load.yaml").string());
  const std::string urdf = "urdf: humanoid_arm.urdf";
  ASSERT_NE(yaml.find(urdf), std::string::npos);
  yaml.replace(yaml.find(urdf), urdf.size(), "urdf: " + (arm / "humanoid_arm.urdf").string());
  yaml += "\nverify: {refine: false}\n";
  pemo::writeFileAtomically(problem.string(), yaml);
  const std::vector<std::string> args{"-q",    "bench", problem.string(), "--solvers",
                                      "slsqp", "--out", out.string()};
  const auto manifest = [this](std::string& runId) {
    std::set<std::string> names;
    for (const auto& [bytes, name] : pemo::readResultManifest(out.string(), &runId)) {
      std::error_code ec;
      EXPECT_EQ(fs::file_size(out / name, ec), bytes) << name;
      names.insert(name);
    }
    for (const auto& entry : fs::directory_iterator(out)) {
      const auto name = entry.path().filename().string();
      EXPECT_TRUE(names.count(name) || name == pemo::ResultStage::kManifest) << name;
    }
    return names;
  };
  ASSERT_LE(runPemo(args, root.string()).exitStatus, 1);
  std::string first, second, third;
  const auto names = manifest(first);
  EXPECT_TRUE(names.count("bench.json") && names.count("performance_profile.csv") &&
              names.count("performance_profile.gp"));
  ASSERT_LE(runPemo(args, root.string()).exitStatus, 1);
  manifest(second);
  EXPECT_NE(first, second);
  const auto failed = runPemo(args, root.string(), "PEMO_TEST_FAIL_WRITE=1 ");
  EXPECT_EQ(failed.exitStatus, 4) << failed.err;
  manifest(third);
  EXPECT_EQ(third, second);
  for (const auto& entry : fs::directory_iterator(root)) {
    const auto name = entry.path().filename().string();
    EXPECT_TRUE(name == "result" || name == ".result.lock" || name == "cheap.yaml")
        << "stray: " << entry.path();
  }
}

TEST_F(CliResultFaults, AFailingWriteIsAnIoErrorAndKeepsThePreviousResult) {
  // Into a folder that does not exist: nothing is left.
  const auto fresh = runPemo(solveArgs(), root.string(), "PEMO_TEST_FAIL_WRITE=1 ");
  EXPECT_EQ(fresh.exitStatus, 4) << fresh.err;
  EXPECT_FALSE(fs::exists(out));
  expectNoStrays();

  ASSERT_LE(runPemo(solveArgs(), root.string()).exitStatus, 1);
  const auto previous = completeResult();
  // The CSV, animation.html, five scripts, summary.json and the manifest: every one of them
  // fails in turn.
  for (int n = 1; n <= 9; ++n) {
    SCOPED_TRACE("write " + std::to_string(n));
    const auto r = runPemo(solveArgs(), root.string(),
                           "PEMO_TEST_FAIL_WRITE=" + std::to_string(n) + " PEMO_GNUPLOT=false ");
    EXPECT_EQ(r.exitStatus, 4) << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("error: " + out.string() + "/", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
    EXPECT_EQ(completeResult(), previous);
    expectNoStrays();
  }
}

TEST_F(CliResultFaults, AnUnwritableParentIsAnIoErrorNamingIt) {
  // Root writes into folders without write permission, but not into sysfs.
  fs::path parent = root;
  if (::geteuid() == 0)
    parent = "/sys";
  else
    fs::permissions(root, fs::perms::owner_read | fs::perms::owner_exec);
  auto args = solveArgs();
  args.back() = (parent / "pemo_result").string();
  const auto r = runPemo(args, "/");
  fs::permissions(root, fs::perms::owner_all);
  EXPECT_EQ(r.exitStatus, 4) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("error: " + (parent / ".pemo_result.lock").string() +
                            ": cannot create the lock file (",
                        0),
            0u)
      << r.err;
  EXPECT_FALSE(fs::exists(parent / "pemo_result"));
}

// With a wall-time limit the solve runs in a child process (solve_watchdog.hpp): a signal
// before it starts reaches it once, as one during it does.
TEST_F(CliResultFaults, ASignalWhileSolvingWritesTheLastIterateAsInterrupted) {
  const std::vector<std::string> limited{"--set", "solver.options.max_wall_time=60"};
  for (const auto& [phase, extra] : {std::pair{"load", std::vector<std::string>{}},
                                     std::pair{"solve", std::vector<std::string>{}},
                                     std::pair{"load", limited}, std::pair{"solve", limited}}) {
    SCOPED_TRACE(std::string(phase) + (extra.empty() ? "" : ", with a wall-time limit"));
    const auto r =
        runPemo(solveArgs(extra), root.string(), std::string("PEMO_TEST_SIGNAL_AT=") + phase + " ");
    EXPECT_EQ(r.exitStatus, 1) << r.err;
    completeResult();
    const auto summary = nlohmann::json::parse(pemo::readTextFile((out / "summary.json").string()));
    EXPECT_EQ(summary.at("status"), "interrupted");
    EXPECT_NE(summary.at("message").get<std::string>().find("SIGTERM"), std::string::npos);
    EXPECT_EQ(summary.at("spline").at("coefficients").size(), 3u);
    expectNoStrays();
  }
}

TEST_F(CliResultFaults, ASignalWhileWritingKeepsThePreviousResultAndEndsGnuplot) {
  ASSERT_LE(runPemo(solveArgs(), root.string()).exitStatus, 1);
  const auto previous = completeResult();
  // A gnuplot that would run for a minute, to show that it ends with pemo.
  const auto slow = root / "slow_gnuplot.sh";
  const auto pidFile = root / "gnuplot.pid";
  pemo::writeFileAtomically(slow.string(),
                            "#!/bin/sh\necho $$ > '" + pidFile.string() + "'\nexec sleep 60\n");
  fs::permissions(slow, fs::perms::owner_all);
  for (const char* phase : {"write", "figures"}) {
    SCOPED_TRACE(phase);
    fs::remove(pidFile);
    const auto started = std::chrono::steady_clock::now();
    const auto r = runPemo(
        solveArgs(), root.string(),
        std::string("PEMO_TEST_SIGNAL_AT=") + phase + " PEMO_GNUPLOT='" + slow.string() + "' ");
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
              30.0);
    EXPECT_EQ(r.exitStatus, 1) << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("interrupted by SIGTERM while writing"), std::string::npos) << r.err;
    EXPECT_EQ(completeResult(), previous);
    if (std::string(phase) == "figures") {
      for (int i = 0; i < 50 && !fs::exists(pidFile); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      std::ifstream in(pidFile);
      pid_t child = 0;
      ASSERT_TRUE(in >> child) << "the slow gnuplot never started";
      EXPECT_NE(::kill(child, 0), 0) << "gnuplot " << child << " outlived pemo";
    }
    fs::remove(pidFile);
    for (const auto& entry : fs::directory_iterator(root)) {
      const auto name = entry.path().filename().string();
      EXPECT_TRUE(name == "result" || name == ".result.lock" || name == "slow_gnuplot.sh")
          << "stray: " << entry.path();
    }
  }
}

TEST_F(CliResultFaults, FourConcurrentRunsLeaveOneOfTheirResults) {
  std::vector<pemo::test::CommandResult> results(4);
  std::vector<std::thread> runs;
  for (auto& result : results)
    runs.emplace_back([&] { result = runPemo(solveArgs(), root.string()); });
  for (auto& run : runs) run.join();
  for (const auto& r : results) EXPECT_LE(r.exitStatus, 1) << r.err;
  const auto id = completeResult();
  EXPECT_NE(id.find("-"), std::string::npos);
  expectNoStrays();
}

#ifndef PEMO_SANITIZED  // timing means nothing under the sanitizers; ASan reserves terabytes of
                        // address space up front, which defeats RLIMIT_AS
// A chain of `joints` revolute joints, alternating axes, and a problem moving every joint by
// 0.5 rad in 2 s with the joint-load cost, written into `dir`; returns the problem file.
std::string chainProblem(const fs::path& dir, int joints) {
  std::ostringstream urdf;
  urdf << "<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n  <link name=\"l0\"/>\n";
  for (int j = 1; j <= joints; ++j) {
    urdf << "  <joint name=\"j" << j << "\" type=\"revolute\"><parent link=\"l" << j - 1
         << "\"/><child link=\"l" << j << "\"/><origin xyz=\"0 0 " << (j == 1 ? 0.0 : 0.05)
         << "\"/><axis xyz=\"" << (j % 2 ? "0 1 0" : "1 0 0")
         << "\"/><limit lower=\"-3\" upper=\"3\" velocity=\"10\" effort=\"1000\"/></joint>\n"
         << "  <link name=\"l" << j
         << "\"><inertial><origin xyz=\"0 0 0.025\"/><mass value=\"0.2\"/>"
         << "<inertia ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" iyy=\"1e-4\" iyz=\"0\" izz=\"1e-5\"/>"
         << "</inertial></link>\n";
  }
  urdf << "</robot>\n";
  pemo::writeFileAtomically((dir / "chain.urdf").string(), urdf.str());
  std::ostringstream start, goal;
  for (int j = 1; j <= joints; ++j) {
    start << (j > 1 ? ", " : "") << "j" << j << ": 0";
    goal << (j > 1 ? ", " : "") << "j" << j << ": 0.5";
  }
  const auto problem = (dir / "chain.yaml").string();
  pemo::writeFileAtomically(problem,
                            "model: {urdf: chain.urdf}\n"
                            "trajectory: {control_points: 12, samples: 60, final_time: 2}\n"
                            "start: {" +
                                start.str() + "}\ngoal: {" + goal.str() +
                                "}\n"
                                "cost: {plugin: joint_load, parameters: {joint: j1}}\n");
  return problem;
}

// 20 joints: the solve stops itself at the limit and the figures get what is left. 160 joints:
// setting up the problem and the backend's first step alone take several times the limit
// (docs/robustness.md, "Time"), so only the watchdog can end the run in time.
TEST_F(CliResultFaults, TheWallTimeLimitHoldsForTheWholeRunOnLargeChains) {
  const double limit = 2.0;
  for (const int joints : {20, 160}) {
    const auto problem = chainProblem(root, joints);
    for (const char* solver : {"ipopt", "slsqp"}) {
      SCOPED_TRACE(std::to_string(joints) + " joints, " + solver);
      const auto started = std::chrono::steady_clock::now();
      const auto r =
          runPemo({"solve", problem, "--solver", solver, "--every", "0", "--set",
                   "solver.options.max_wall_time=" + std::to_string(limit), "--out", out.string()},
                  root.string());
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      EXPECT_EQ(r.exitStatus, 1) << r.err;
      EXPECT_LE(elapsed, limit + std::max(1.0, 0.1 * limit)) << r.err;
      completeResult();
      const auto summary =
          nlohmann::json::parse(pemo::readTextFile((out / "summary.json").string()));
      EXPECT_EQ(summary.at("status"), "time_limit") << summary.at("message");
      EXPECT_EQ(summary.at("spline").at("coefficients").size(), static_cast<std::size_t>(joints));
      expectNoStrays({"chain.urdf", "chain.yaml"});
    }
  }
}

// A backend step that never returns (the test seam stalls the iteration callback at iteration
// 3): the watchdog writes the last iterate the child reported, with the iterations it counted.
TEST_F(CliResultFaults, TheWatchdogWritesTheLastIterateOfAStuckSolve) {
  const double limit = 1.0;
  for (const char* solver : {"ipopt", "slsqp"}) {
    SCOPED_TRACE(solver);
    const auto started = std::chrono::steady_clock::now();
    const auto r = runPemo(solveArgs({"--solver", solver, "--set",
                                      "solver.options.max_wall_time=" + std::to_string(limit)}),
                           root.string(), "PEMO_TEST_STALL_AT=3 ");
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    EXPECT_EQ(r.exitStatus, 1) << r.err;
    EXPECT_GE(elapsed, limit);
    EXPECT_LE(elapsed, limit + 1.0) << r.err;
    const auto summary = stuckAtThirdIterate();
    EXPECT_TRUE(summary.at("objective").is_number());
    EXPECT_EQ(summary.at("spline").at("coefficients").size(), 3u);
    expectNoStrays();
  }
}

// With via points at free times x holds their times too (after the control points): a stuck
// solve of such a problem is written from its last iterate, its via times read from it.
TEST_F(CliResultFaults, AStuckSolveWithFreeViaTimesIsWrittenFromItsLastIterate) {
  const auto problem = fs::path(PEMO_SOURCE_DIR) / "tests" / "tasks" / "ur5_free_via_problem.yaml";
  const auto r = runPemo({"-q", "solve", problem.string(), "--solver", "ipopt", "--every", "0",
                          "--set", "solver.options.max_wall_time=1", "--out", out.string()},
                         root.string(), "PEMO_TEST_STALL_AT=3 ");
  EXPECT_EQ(r.exitStatus, 1) << r.err;
  const auto summary = stuckAtThirdIterate(6);  // the joint-space figures and the tool's path
  const auto& vias = summary.at("via_points");
  ASSERT_EQ(vias.size(), 3u);
  EXPECT_TRUE(vias[0].at("free_time").get<bool>());
  EXPECT_GT(vias[0].at("time").get<double>(), 0.0);
  EXPECT_LT(vias[0].at("time").get<double>(), vias[2].at("time").get<double>());
}

// Several starts stuck at once (SLSQP's run in parallel): the result is the best of their last
// iterates, and the summary names that start.
TEST_F(CliResultFaults, AStuckMultiStartSolveIsWrittenFromItsBestStart) {
  const auto r = runPemo(solveArgs({"--solver", "slsqp", "--set", "solver.starts=2", "--set",
                                    "solver.options.max_wall_time=1"}),
                         root.string(), "PEMO_TEST_STALL_AT=3 ");
  EXPECT_EQ(r.exitStatus, 1) << r.err;
  completeResult();
  const auto summary = nlohmann::json::parse(pemo::readTextFile((out / "summary.json").string()));
  EXPECT_EQ(summary.at("status"), "time_limit");
  const int best = summary.at("best_start").get<int>();
  EXPECT_NE(summary.at("message").get<std::string>().find(
                "the best of the 2 starts' last iterates (start " + std::to_string(best) + ")"),
            std::string::npos)
      << summary.at("message");
  ASSERT_EQ(summary.at("starts").size(), 1u);
  EXPECT_EQ(summary.at("starts")[0].at("index"), best);
  EXPECT_TRUE(summary.at("objective").is_number());
  expectNoStrays();
}

// With a wall-time limit pemo solves in a child process: a SIGTERM sent to pemo reaches the
// solve, which stops at its next iteration and writes the last iterate as interrupted.
TEST_F(CliResultFaults, ASignalToAWatchedSolveStopsIt) {
  const auto problem = chainProblem(root, 20);
  const auto started = std::chrono::steady_clock::now();
  const auto r = runPemo({"solve", problem, "--solver", "ipopt", "--every", "0", "--set",
                          "solver.options.max_wall_time=30", "--out", out.string()},
                         "", "{ sleep 1; kill -TERM $$; } & exec ");
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(r.exitStatus, 1) << r.err;
  EXPECT_LT(elapsed, 10.0);
  completeResult();
  const auto summary = nlohmann::json::parse(pemo::readTextFile((out / "summary.json").string()));
  EXPECT_EQ(summary.at("status"), "interrupted") << summary.at("message");
  expectNoStrays({"chain.urdf", "chain.yaml"});
}

// A terminal's Ctrl-C (or `timeout`, or a kill of the group) signals pemo's whole process group:
// the watched solve must still see one signal, not that one and pemo's forwarded copy (two
// signals end a solve without writing the interrupted result).
TEST_F(CliResultFaults, ASignalToAWatchedSolvesProcessGroupStopsItOnce) {
  const auto problem = chainProblem(root, 20);
  const auto r = runPemo({"solve", problem, "--solver", "ipopt", "--every", "0", "--set",
                          "solver.options.max_wall_time=30", "--out", out.string()},
                         "", "{ sleep 1; kill -TERM -$$; } & exec setsid ");
  EXPECT_EQ(r.exitStatus, 1) << r.err;
  completeResult();
  const auto summary = nlohmann::json::parse(pemo::readTextFile((out / "summary.json").string()));
  EXPECT_EQ(summary.at("status"), "interrupted") << summary.at("message");
  expectNoStrays({"chain.urdf", "chain.yaml"});
}

// The watchdog never ends a child that is renaming its result into place (killed there, OUTDIR
// could be left exchanged while pemo said it was unchanged, or foreign files left in the stage):
// a commit that runs past limit + slack is waited for, and the result is complete.
TEST_F(CliResultFaults, TheWatchdogLetsAResultBeingPutInPlaceFinish) {
  const auto r = runPemo(solveArgs({"--set", "solver.options.max_wall_time=2"}), root.string(),
                         "PEMO_TEST_COMMIT_DELAY=3.5 ");
  EXPECT_EQ(r.exitStatus, 1) << r.err;  // solveArgs' iteration limit
  completeResult();
  const auto summary = nlohmann::json::parse(pemo::readTextFile((out / "summary.json").string()));
  EXPECT_EQ(summary.at("status"), "iteration_limit");
  expectNoStrays();
}

// A caller that ignores SIGCHLD (inherited across exec) must not make the watched solve's exit
// status vanish: pemo waits for its child with SIGCHLD at its default.
TEST_F(CliResultFaults, AWatchedSolveKeepsItsExitStatusWhenSigchldIsIgnored) {
  const auto r = runPemo(solveArgs({"--set", "solver.options.max_wall_time=60"}), root.string(),
                         "env --ignore-signal=CHLD ");
  EXPECT_EQ(r.exitStatus, 1) << r.err;
  completeResult();
  const auto summary = nlohmann::json::parse(pemo::readTextFile((out / "summary.json").string()));
  EXPECT_EQ(summary.at("status"), "iteration_limit");
  expectNoStrays();
}

TEST_F(CliResultFaults, AnAddressSpaceLimitIsOneLineExitThreeAndKeepsThePreviousResult) {
  ASSERT_LE(runPemo(solveArgs(), root.string()).exitStatus, 1);
  const auto previous = completeResult();
  // 100000 samples pass every cap; the dense grid alone needs 1e6 x 31 doubles (236 MiB).
  const auto r = runPemo(solveArgs({"--set", "trajectory.samples=100000", "--solver", "ipopt"}),
                         root.string(), "ulimit -v 400000 && ");
  EXPECT_EQ(r.exitStatus, 3) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("error: out of memory"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("MiB"), std::string::npos) << r.err;
  EXPECT_EQ(completeResult(), previous);
  expectNoStrays();
}

TEST_F(CliResultFaults, AGnuplotThatRunsOutOfMemoryIsNotCalledMissing) {
  ASSERT_EQ(std::system("gnuplot --version >/dev/null 2>&1"), 0)
      << "gnuplot (gnuplot-nox, scripts/debian-packages.txt) is not installed";
  // 50 MB: enough for this small solve with its animation page (pemo needs about 35 MB),
  // too little for gnuplot's shared libraries (it fails up to about 70 MB).
  auto args = solveArgs();
  args.erase(args.begin());  // not quiet: the warning is the point
  const auto r = runPemo(args, root.string(), "ulimit -v 50000 && ");
  EXPECT_LE(r.exitStatus, 1) << r.err;
  EXPECT_NE(r.err.find("warning: gnuplot"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("not found"), std::string::npos) << r.err;
  completeResult();
  const auto summary = nlohmann::json::parse(pemo::readTextFile((out / "summary.json").string()));
  EXPECT_EQ(summary.at("figures").at("missing").size(), 5u);
  EXPECT_NE(summary.at("figures").at("reason").get<std::string>().find("gnuplot"),
            std::string::npos);
}
#endif

}  // namespace
