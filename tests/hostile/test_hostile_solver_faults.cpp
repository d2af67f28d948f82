// Solver faults through the real `pemo solve`: a cost that throws or returns NaN mid-solve, the
// wall-time limit, a problem Ipopt finds infeasible. Each must exit 1 and still write
// summary.json with the status, the message and the last iterate.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "pemo/core/atomic_file.hpp"
#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;
using pemo::test::runPemo;

struct Fault {
  std::string problem;  ///< in tests/hostile/faults
  std::string backend;
  std::string status;   ///< expected in summary.json
  std::string message;  ///< a piece of summary.json's message
  int minEvaluations;   ///< evaluations that must have succeeded before the fault
  int minIterations;    ///< 0 where the fault may come before the first iteration ends
};

void PrintTo(const Fault& f, std::ostream* os) {
  *os << f.problem << " with " << f.backend;
}

class HostileSolverFaults : public ::testing::TestWithParam<Fault> {};

bool finiteNumber(const nlohmann::json& value) {
  return value.is_number() && std::isfinite(value.get<double>());
}

TEST_P(HostileSolverFaults, ExitOneWithTheStatusAndTheLastIterateWritten) {
  const Fault& f = GetParam();
  const fs::path work =
      fs::temp_directory_path() / ("pemo_fault_" + std::to_string(::getpid()) + "_" +
                                   fs::path(f.problem).stem().string() + "_" + f.backend);
  fs::remove_all(work);
  const fs::path out = work / "out";
  const auto r = runPemo({"-q", "--plugin-path", PEMO_TEST_BAD_PLUGIN_DIR, "solve",
                          (fs::path(PEMO_HOSTILE_DIR) / "faults" / f.problem).string(), "--solver",
                          f.backend, "--out", out.string()});
  EXPECT_EQ(r.exitStatus, 1) << r.err;
  EXPECT_TRUE(r.err.empty()) << "quiet: " << r.err;
  ASSERT_TRUE(fs::exists(out / "summary.json")) << r.err;
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));

  const auto summary = nlohmann::json::parse(pemo::readTextFile((out / "summary.json").string()));
  EXPECT_EQ(summary.at("status"), f.status) << summary.at("message");
  EXPECT_FALSE(summary.at("success").get<bool>());
  const std::string message = summary.at("message");
  EXPECT_NE(message.find(f.message), std::string::npos) << message;
  EXPECT_GE(summary.at("evaluations").get<int>(), f.minEvaluations);
  // Stopped before its first evaluation, the result can only be the guess, and must say so.
  if (summary.at("evaluations").get<int>() == 0) {
    EXPECT_NE(message.find("the result is the initial guess"), std::string::npos) << message;
  }
  EXPECT_GE(summary.at("iterations").get<int>(), f.minIterations);

  // The last iterate: a complete, finite spline (every joint's control points) and t_f.
  EXPECT_TRUE(finiteNumber(summary.at("final_time"))) << summary.at("final_time");
  const int controlPoints = summary.at("control_points");
  const auto& coefficients = summary.at("spline").at("coefficients");
  ASSERT_EQ(coefficients.size(), summary.at("joints").size());
  for (const auto& [joint, values] : coefficients.items()) {
    ASSERT_EQ(static_cast<int>(values.size()), controlPoints) << joint;
    for (const auto& v : values) EXPECT_TRUE(finiteNumber(v)) << joint << ": " << v;
  }
  // Evaluated there before the fault, so its objective is known.
  EXPECT_TRUE(finiteNumber(summary.at("objective"))) << summary.at("objective");
  fs::remove_all(work);
}

// The misbehaving cost fails from its 11th evaluation (one is pemo's scaling at the guess).
// The wall-time limit counts from pemo's start and may strike before Ipopt's first iteration on
// a loaded machine; under the sanitizers the watchdog stopped the solving process (at the limit
// plus a quarter of its slack) before it had reported an iterate or counted an evaluation.
// Then the last iterate is the start, which the test accepts.
const Fault kFaults[] = {
    {"cost_throws_mid_solve.yaml", "slsqp", "evaluation_error", "asked to throw in running", 9, 1},
    {"cost_throws_mid_solve.yaml", "ipopt", "evaluation_error", "asked to throw in running", 9, 1},
    {"cost_nan_mid_solve.yaml", "slsqp", "evaluation_error", "running returned nan", 9, 1},
    {"cost_nan_mid_solve.yaml", "ipopt", "evaluation_error", "running returned nan", 9, 1},
    {"wall_time_limit.yaml", "slsqp", "time_limit", "wall-time limit of 0.005000 s reached", 0, 0},
    {"wall_time_limit.yaml", "ipopt", "time_limit", "wall-time limit of 0.005000 s reached", 0, 0},
    {"unreachable_in_time.yaml", "ipopt", "infeasible", "point of local infeasibility", 1, 1},
};

INSTANTIATE_TEST_SUITE_P(Faults, HostileSolverFaults, ::testing::ValuesIn(kFaults),
                         [](const ::testing::TestParamInfo<Fault>& info) {
                           return fs::path(info.param.problem).stem().string() + "_" +
                                  info.param.backend;
                         });

}  // namespace
