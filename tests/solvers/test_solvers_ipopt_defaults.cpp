// pemo's own Ipopt defaults: listed by `pemo solvers ipopt`, set on every solve, and overridden
// by a user's ipopt.* key. What Ipopt received is read back from Ipopt itself: with
// print_user_options it writes every option set on the application, and whether it was used.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>

#include <IpUtils.hpp>

#include "pemo/core/error.hpp"
#include "pemo/solvers/registry.hpp"
#include "solvers_test_problems.hpp"

namespace pemo::solvers {
namespace {

namespace fs = std::filesystem;

struct UsedOption {
  std::string value;
  std::string used;
};

// Solves HS071 with Ipopt and returns Ipopt's "List of user-set options" (name -> value, used).
std::map<std::string, UsedOption> optionsIpoptReceived(SolverOptions options) {
  const fs::path file =
      fs::temp_directory_path() / ("pemo_ipopt_defaults_" + std::to_string(::getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  options.backendOptions["ipopt.print_user_options"] = "yes";
  options.backendOptions["ipopt.output_file"] = file.string();
  options.backendOptions["ipopt.file_print_level"] = "1";
  test::SpecProblem problem(test::hs071().spec);
  const SolveResult r = makeSolver("ipopt")->solve(problem, options);
  EXPECT_TRUE(r.success()) << r.backendMessage;

  std::map<std::string, UsedOption> received;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string name, equals;
    UsedOption option;
    if (words >> name >> equals >> option.value >> option.used && equals == "=")
      received[name] = option;
  }
  in.close();
  fs::remove(file);
  EXPECT_FALSE(received.empty()) << "no option list in " << file;
  return received;
}

// Ipopt option name -> pemo's default, from the backend's option list.
std::map<std::string, std::string> pemoDefaults() {
  std::map<std::string, std::string> defaults;
  for (const OptionInfo& o : makeSolver("ipopt")->backendOptions())
    if (o.description.find("pemo's default") != std::string::npos)
      defaults[o.name.substr(std::string("ipopt.").size())] = o.defaultValue;
  return defaults;
}

TEST(SolversIpoptDefaults, ListedWithPemosValue) {
  const auto defaults = pemoDefaults();
  ASSERT_EQ(defaults.count("linear_solver"), 1u);
  EXPECT_EQ(defaults.at("linear_solver"), "pemo") << "pemo's LDLᵀ (docs/solvers.md)";
  ASSERT_EQ(defaults.count("mumps_pivot_order"), 1u);
  EXPECT_EQ(defaults.at("mumps_pivot_order"), "0") << "AMD (docs/solvers.md)";
  ASSERT_EQ(defaults.count("ma27_pivtol"), 1u);
  EXPECT_EQ(defaults.at("ma27_pivtol"), "1e-12") << "docs/solvers.md";
}

// pemo's LDLᵀ sits in Ipopt's MA27 slot, so Ipopt is told "ma27", and linear_system_scaling
// "none": its MA27 default, mc19, would go looking for HSL.
TEST(SolversIpoptDefaults, PemoLinearSolverReachesIpoptAsTheMa27Slot) {
  const auto received = optionsIpoptReceived({});
  ASSERT_EQ(received.count("linear_solver"), 1u);
  EXPECT_EQ(received.at("linear_solver").value, "ma27");
  EXPECT_EQ(received.at("linear_solver").used, "yes");
  ASSERT_EQ(received.count("linear_system_scaling"), 1u);
  EXPECT_EQ(received.at("linear_system_scaling").value, "none");
  EXPECT_EQ(received.at("linear_system_scaling").used, "yes");
  ASSERT_EQ(received.count("ma27_pivtol"), 1u);
  EXPECT_EQ(std::stod(received.at("ma27_pivtol").value), 1e-12);
  EXPECT_EQ(received.at("ma27_pivtol").used, "yes") << "set but Ipopt never read it";
}

TEST(SolversIpoptDefaults, MumpsDefaultsReachIpoptWhenMumpsIsChosen) {
  SolverOptions options;
  options.backendOptions["ipopt.linear_solver"] = "mumps";
  const auto received = optionsIpoptReceived(options);
  ASSERT_EQ(received.count("linear_solver"), 1u);
  EXPECT_EQ(received.at("linear_solver").value, "mumps");
  ASSERT_EQ(received.count("mumps_pivot_order"), 1u);
  EXPECT_EQ(received.at("mumps_pivot_order").value, "0");
  EXPECT_EQ(received.at("mumps_pivot_order").used, "yes") << "set but Ipopt never read it";
}

TEST(SolversIpoptDefaults, UserValueWins) {
  SolverOptions options;
  // Ipopt's own defaults (the listing says which they are): MUMPS with its automatic pivot
  // order 7.
  options.backendOptions["ipopt.linear_solver"] = "mumps";
  options.backendOptions["ipopt.mumps_pivot_order"] = "7";
  const auto received = optionsIpoptReceived(options);
  ASSERT_EQ(received.count("mumps_pivot_order"), 1u);
  EXPECT_EQ(received.at("mumps_pivot_order").value, "7");
  EXPECT_EQ(received.at("linear_solver").value, "mumps");
}

// Ipopt's MA27 slot holds pemo's solver, and HSL's MC19 is not there: both would otherwise end
// in a silent substitute or in Ipopt ending the process.
TEST(SolversIpoptDefaults, HslChoicesThatClashAreRefusedInWords) {
  auto ipopt = makeSolver("ipopt");
  auto with = [](const char* value) {
    SolverOptions options;
    options.backendOptions["ipopt.linear_solver"] = value;
    return options;
  };
  try {
    ipopt->checkOptions(with("ma27"));
    FAIL() << "ma27 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("MA27 slot"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(ipopt->checkOptions(with("pemo")));
  EXPECT_NO_THROW(ipopt->checkOptions(with("mumps")));
}

// The pemo executable, and this test, link a cheap clock for the timing Ipopt does on every step
// (solvers/ipopt_clock/). libipopt's calls must reach it: the process's first definition of
// each clock, the one a PLT binds to, is the program's.
TEST(SolversIpoptClocks, TheOptInReplacesIpoptsClocksForTheWholeProgram) {
  EXPECT_EQ(dlsym(RTLD_DEFAULT, "_ZN5Ipopt7CpuTimeEv"), reinterpret_cast<void*>(&Ipopt::CpuTime));
  EXPECT_EQ(dlsym(RTLD_DEFAULT, "_ZN5Ipopt7SysTimeEv"), reinterpret_cast<void*>(&Ipopt::SysTime));
  test::SpecProblem problem(test::hs071().spec);
  const SolveResult r = makeSolver("ipopt")->solve(problem, SolverOptions{});
  ASSERT_TRUE(r.success()) << r.backendMessage;
  EXPECT_EQ(Ipopt::SysTime(), 0.0) << "a solve without timing options left the precise clocks on";
}

// The cheap clock forwards to Ipopt's own when Ipopt's CPU time matters: with max_cpu_time set,
// a callback that sleeps uses wall time but no CPU time, so the solve must not stop on CPU time.
// (With the cheap clock, a wall clock, it stops at once; this test fails then.)
TEST(SolversIpoptClocks, MaxCpuTimeCountsCpuSecondsNotSleep) {
  // The limit is set from this machine's own CPU cost of the solve, so that a slow build
  // (sanitizers, a loaded CI runner) cannot exceed it with real work; the sleep then adds
  // three limits of wall time that a wall clock would count and a CPU clock must not.
  test::SpecProblem plain(test::hs071().spec);
  const std::clock_t start = std::clock();
  const SolveResult first = makeSolver("ipopt")->solve(plain, SolverOptions{});
  const double cpu = double(std::clock() - start) / CLOCKS_PER_SEC;
  ASSERT_TRUE(first.success()) << first.backendMessage;
  ASSERT_GT(first.evaluations.valueCalls, 0);
  const double limit = std::max(0.02, 4.0 * cpu + 0.01);
  const auto pause = std::chrono::duration<double>(3.0 * limit / first.evaluations.valueCalls);

  test::ProblemSpec spec = test::hs071().spec;
  const auto values = spec.values;
  spec.values = [values, pause](const Eigen::VectorXd& x, double& f,
                                Eigen::Ref<Eigen::VectorXd> c) {
    std::this_thread::sleep_for(pause);
    values(x, f, c);
  };
  test::SpecProblem problem(spec);
  SolverOptions options;
  options.backendOptions["ipopt.max_cpu_time"] = std::to_string(limit);
  const SolveResult r = makeSolver("ipopt")->solve(problem, options);
  EXPECT_TRUE(r.success()) << toString(r.status) << " " << r.backendMessage << " (limit " << limit
                           << " s)";
  EXPECT_GT(r.wallTime, limit) << "the solve did not sleep long enough to show the difference";
}

}  // namespace
}  // namespace pemo::solvers
