// pemo's LDLᵀ sits in Ipopt's MA27 slot, and Ipopt's loader fills that slot with libhsl.so's
// routines whenever it loads the library (here for MC19 scaling with MUMPS). With a libhsl.so
// on the library path (ctest sets LD_LIBRARY_PATH to the fake one of fake_hsl.cpp), a solve
// with pemo's solver after one that loaded HSL must still run pemo's, also when pemo's had been
// put into the slot before.
#include <gtest/gtest.h>

#include <dlfcn.h>

#include "pemo/core/error.hpp"
#include "pemo/solvers/registry.hpp"
#include "solvers_test_problems.hpp"

namespace pemo::solvers {
namespace {

// The fake library's count of its MA27 calls, or nullptr when no libhsl.so is on the path.
int* fakeMa27Calls() {
  void* library = dlopen("libhsl.so", RTLD_LAZY);
  return library == nullptr ? nullptr
                            : static_cast<int*>(dlsym(library, "pemo_fake_hsl_ma27_calls"));
}

SolveResult solveHs071(const std::map<std::string, std::string>& backendOptions) {
  test::SpecProblem problem(test::hs071().spec);
  SolverOptions options;
  options.backendOptions = backendOptions;
  return makeSolver("ipopt")->solve(problem, options);
}

TEST(SolversIpoptHslSlot, PemosSolverRunsAfterIpoptLoadedHsl) {
  int* calls = fakeMa27Calls();
  ASSERT_NE(calls, nullptr) << "no fake libhsl.so on LD_LIBRARY_PATH (ctest sets it)";
  const SolveResult before = solveHs071({});
  ASSERT_TRUE(before.success()) << before.backendMessage;
  const SolveResult loadsHsl =
      solveHs071({{"ipopt.linear_solver", "mumps"}, {"ipopt.linear_system_scaling", "mc19"}});
  ASSERT_TRUE(loadsHsl.success()) << loadsHsl.backendMessage;
  ASSERT_EQ(*calls, 0) << "MUMPS with MC19 scaling ran HSL's MA27";

  const SolveResult after = solveHs071({});
  EXPECT_TRUE(after.success()) << after.backendMessage;
  EXPECT_EQ(*calls, 0) << "the solve with pemo's solver ran libhsl.so's MA27";
  EXPECT_NEAR(after.objective, test::hs071().fStar, 1e-6 * test::hs071().fStar);
}

// MC19 is HSL's scaling for HSL's solvers; with pemo's, Ipopt would load libhsl.so over it.
TEST(SolversIpoptHslSlot, Mc19WithPemosSolverIsRefusedInWords) {
  SolverOptions options;
  options.backendOptions["ipopt.linear_system_scaling"] = "mc19";
  ASSERT_NE(fakeMa27Calls(), nullptr) << "no fake libhsl.so on LD_LIBRARY_PATH (ctest sets it)";
  try {
    makeSolver("ipopt")->checkOptions(options);
    FAIL() << "mc19 accepted with pemo's linear solver";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pemo"), std::string::npos) << e.what();
  }
  options.backendOptions["ipopt.linear_solver"] = "mumps";
  EXPECT_NO_THROW(makeSolver("ipopt")->checkOptions(options));
}

}  // namespace
}  // namespace pemo::solvers
