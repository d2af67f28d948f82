// The registry and what is specific to one backend: pass-through options, the exact Hessian,
// serialized Ipopt solves.
#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "pemo/core/error.hpp"
#include "pemo/solvers/registry.hpp"
#include "solvers_test_problems.hpp"

namespace pemo::solvers {
namespace {

using test::SpecProblem;

TEST(SolversRegistry, KnowsTheBuiltinBackends) {
  const auto names = solverNames();
  for (const char* name : {"slsqp", "ipopt", "mma", "ccsaq"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
    EXPECT_EQ(makeSolver(name)->name(), name);
  }
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
}

TEST(SolversRegistry, UnknownNameListsTheKnownOnes) {
  try {
    makeSolver("snopt");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'snopt'"), std::string::npos) << message;
    EXPECT_NE(message.find("slsqp"), std::string::npos) << message;
    EXPECT_NE(message.find("ipopt"), std::string::npos) << message;
  }
}

TEST(SolversRegistry, StatusNames) {
  EXPECT_STREQ(toString(SolveStatus::Solved), "solved");
  EXPECT_STREQ(toString(SolveStatus::NumericalError), "numerical_error");
  EXPECT_STREQ(toString(SolveStatus::EvaluationError), "evaluation_error");
  EXPECT_STREQ(toString(SolveStatus::InvalidProblem), "invalid_problem");
}

TEST(SolversIpopt, PassThroughOptionsAreCheckedAndApplied) {
  auto ipopt = makeSolver("ipopt");
  SpecProblem problem(test::rosenbrockDisk().spec);
  SolverOptions options;
  options.backendOptions["ipopt.mu_strategy"] = "sideways";
  EXPECT_THROW(ipopt->checkOptions(options), InputError);
  options.backendOptions["ipopt.mu_strategy"] = "adaptive";
  options.backendOptions["ipopt.max_iter"] = "-1";
  EXPECT_THROW(ipopt->checkOptions(options), InputError);
  options.backendOptions["ipopt.max_iter"] = "two";
  EXPECT_THROW(ipopt->checkOptions(options), InputError);
  // A pass-through option overrides pemo's own setting of the same Ipopt option.
  options.backendOptions["ipopt.max_iter"] = "2";
  const SolveResult result = ipopt->solve(problem, options);
  EXPECT_EQ(result.status, SolveStatus::IterationLimit) << result.backendMessage;
  EXPECT_EQ(result.backendMessage, "Maximum_Iterations_Exceeded");
  EXPECT_EQ(result.backendCode, -1);
}

TEST(SolversIpopt, ListsRegisteredOptions) {
  const auto list = makeSolver("ipopt")->backendOptions();
  const auto tol = std::find_if(list.begin(), list.end(),
                                [](const OptionInfo& o) { return o.name == "ipopt.tol"; });
  ASSERT_NE(tol, list.end());
  EXPECT_EQ(tol->type, "number");
  EXPECT_GT(list.size(), 100u);
}

TEST(SolversIpopt, UsesTheExactHessianWhenGiven) {
  const test::KnownProblem known = test::hs071();
  SpecProblem withHessian(known.spec);
  withHessian.useHessian = true;
  const SolveResult exact = makeSolver("ipopt")->solve(withHessian, {});
  ASSERT_EQ(exact.status, SolveStatus::Solved) << exact.backendMessage;
  EXPECT_GT(exact.evaluations.hessian, 0);
  EXPECT_NEAR(exact.objective, known.fStar, 1e-6);

  SpecProblem without(known.spec);
  const SolveResult limited = makeSolver("ipopt")->solve(without, {});
  EXPECT_EQ(limited.evaluations.hessian, 0);
}

TEST(SolversIpopt, ConcurrentSolvesAreSerializedAndCorrect) {
  std::vector<SolveResult> results(3);
  std::vector<std::thread> threads;
  for (auto& slot : results) {
    threads.emplace_back([&slot] {
      SpecProblem problem(test::hs071().spec);
      slot = makeSolver("ipopt")->solve(problem, {});
    });
  }
  for (auto& t : threads) t.join();
  for (const SolveResult& r : results) {
    EXPECT_EQ(r.status, SolveStatus::Solved) << r.backendMessage;
    EXPECT_NEAR(r.objective, 17.0140173, 1e-6);
  }
}

TEST(SolversNlopt, PassThroughOptionsAreCheckedPerAlgorithm) {
  SolverOptions options;
  options.backendOptions["nlopt.inner_maxeval"] = "5";
  EXPECT_NO_THROW(makeSolver("mma")->checkOptions(options));
  EXPECT_THROW(makeSolver("slsqp")->checkOptions(options), InputError);
  options.backendOptions.clear();
  options.backendOptions["nlopt.maxeval"] = "2.5";
  EXPECT_THROW(makeSolver("slsqp")->checkOptions(options), InputError);
  options.backendOptions["nlopt.maxeval"] = "2";
  SpecProblem problem(test::rosenbrockDisk().spec);
  const SolveResult result = makeSolver("slsqp")->solve(problem, options);
  EXPECT_EQ(result.status, SolveStatus::IterationLimit);
  EXPECT_EQ(result.backendMessage, "MAXEVAL_REACHED");
  EXPECT_EQ(result.iterations, 2);
}

TEST(SolversNlopt, EqualityRowsAreRejectedByInequalityOnlyAlgorithms) {
  for (const char* name : {"mma", "ccsaq"}) {
    SpecProblem problem(test::equalityLeastSquares().spec);
    const SolveResult result = makeSolver(name)->solve(problem, {});
    EXPECT_EQ(result.status, SolveStatus::InvalidProblem) << name;
    EXPECT_EQ(result.message, std::string(name) + " does not support equality constraints (row 0)");
    EXPECT_EQ(problem.valueCalls, 0);
  }
}

}  // namespace
}  // namespace pemo::solvers
