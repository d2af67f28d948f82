// The problems every registered backend must solve (or, for backends without equality rows,
// reject before running).
#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include "pemo/solvers/registry.hpp"
#include "solvers_test_problems.hpp"

namespace pemo::solvers {
namespace {

using test::KnownProblem;
using test::SpecProblem;

std::vector<std::string> problemNames() {
  std::vector<std::string> names;
  for (const KnownProblem& p : test::knownProblems()) names.push_back(p.name);
  return names;
}

KnownProblem problemNamed(const std::string& name) {
  for (KnownProblem& p : test::knownProblems()) {
    if (p.name == name) return p;
  }
  throw std::runtime_error("no test problem " + name);
}

// Every registered backend by its name, and Ipopt once more with MUMPS, the linear solver it
// ships with, instead of pemo's LDLᵀ (pemo's default).
constexpr const char* kIpoptMumps = "ipopt_mumps";

std::vector<std::string> backendLabels() {
  std::vector<std::string> labels = solverNames();
  labels.push_back(kIpoptMumps);
  return labels;
}

// Backends whose solution of a shared problem pemo's optimality certificate refuses
// (docs/solvers.md). CCSAQ is not used by the tasks. SLSQP, MMA and CCSAQ on rosenbrock_disk and
// hs035 get there since a restart stops at the first iterate pemo certifies: the restarts' tighter
// tolerance had taken them past such iterates to stops that were not.
bool notCertified(const std::string& label, const std::string& problem) {
  return label == "ccsaq" && problem == "annulus_lower_side";
}

class SolversShared : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(SolversShared, ReachesKnownOptimum) {
  const auto& [label, problemName] = GetParam();
  const KnownProblem known = problemNamed(problemName);
  SpecProblem problem(known.spec);
  const std::string solverName = label == kIpoptMumps ? "ipopt" : label;
  auto solver = makeSolver(solverName);
  SolverOptions options;
  if (label == kIpoptMumps) options.backendOptions["ipopt.linear_solver"] = "mumps";
  const SolveResult result = solver->solve(problem, options);

  if (known.hasEqualities && !solver->supportsEqualities()) {
    EXPECT_EQ(result.status, SolveStatus::InvalidProblem);
    EXPECT_NE(result.message.find("equality"), std::string::npos) << result.message;
    EXPECT_EQ(problem.valueCalls, 0);
    return;
  }
  if (notCertified(label, problemName)) {
    // A finding, not a pass: the backend ends near the optimum (f to 1e-6, x to 1e-4) but
    // stops on small changes of f and x before stationarity reaches 1e-6, even after a restart
    // with its tolerance at 1e-12. Should it get there, this case must move to the others.
    EXPECT_EQ(result.status, SolveStatus::NotOptimal) << toString(result.status);
    EXPECT_GT(result.optimality.stationarity, result.optimality.tolerances.stationarity);
    EXPECT_LE(result.maxViolation, options.constraintTolerance);
    EXPECT_NEAR(result.objective, known.fStar, 1e-6 * std::max(1.0, std::abs(known.fStar)));
    return;
  }
  ASSERT_TRUE(result.success()) << toString(result.status) << ": " << result.backendMessage << " "
                                << result.message;
  EXPECT_EQ(result.solver, solverName);
  EXPECT_LE(result.maxViolation, options.constraintTolerance);
  // Success means certified: pemo's KKT check holds at the backend's point.
  EXPECT_TRUE(result.optimality.certified) << result.optimality.describe();
  EXPECT_NE(result.optimality.multipliers, MultiplierSource::None);
  EXPECT_NEAR(result.objective, known.fStar, 1e-6 * std::max(1.0, std::abs(known.fStar)));
  ASSERT_EQ(result.x.size(), known.spec.n);
  for (Eigen::Index i = 0; i < known.xStar.size(); ++i) {
    EXPECT_NEAR(result.x[i], known.xStar[i], 1e-4) << "x[" << i << "]";
  }
  EXPECT_GT(result.iterations, 0);
  EXPECT_GT(result.evaluations.valueCalls, 0);
  EXPECT_GT(result.evaluations.derivativeCalls, 0);
  EXPECT_GT(result.wallTime, 0.0);
}

std::string caseName(const ::testing::TestParamInfo<SolversShared::ParamType>& info) {
  return std::get<0>(info.param) + "_" + std::get<1>(info.param);
}

INSTANTIATE_TEST_SUITE_P(AllBackends, SolversShared,
                         ::testing::Combine(::testing::ValuesIn(backendLabels()),
                                            ::testing::ValuesIn(problemNames())),
                         caseName);

}  // namespace
}  // namespace pemo::solvers
