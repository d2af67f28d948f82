// pemo's own Ipopt defaults: listed by `pemo solvers ipopt`, set on every solve, and overridden
// by a user's ipopt.* key. What Ipopt received is read back from Ipopt itself: with
// print_user_options it writes every option set on the application, and whether it was used.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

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
  ASSERT_EQ(defaults.count("mumps_pivot_order"), 1u);
  EXPECT_EQ(defaults.at("mumps_pivot_order"), "0") << "AMD (docs/solvers.md)";
}

TEST(SolversIpoptDefaults, EveryDefaultReachesIpopt) {
  const auto received = optionsIpoptReceived({});
  const auto defaults = pemoDefaults();
  ASSERT_FALSE(defaults.empty());
  for (const auto& [name, value] : defaults) {
    ASSERT_EQ(received.count(name), 1u) << name << " was not set";
    EXPECT_EQ(received.at(name).value, value) << name;
    EXPECT_EQ(received.at(name).used, "yes") << name << " was set but Ipopt never read it";
  }
}

TEST(SolversIpoptDefaults, UserValueWins) {
  SolverOptions options;
  for (const auto& [name, value] : pemoDefaults()) {
    // Ipopt's own default differs from pemo's (the listing says which it is); 7 is MUMPS's
    // automatic pivot order.
    ASSERT_EQ(name, "mumps_pivot_order") << "give this test a user value for " << name;
    options.backendOptions["ipopt." + name] = "7";
  }
  const auto received = optionsIpoptReceived(options);
  ASSERT_EQ(received.count("mumps_pivot_order"), 1u);
  EXPECT_EQ(received.at("mumps_pivot_order").value, "7");
}

}  // namespace
}  // namespace pemo::solvers
