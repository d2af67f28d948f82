// Solve time of each backend on a problem shaped like the trajectory problem: n control values,
// K >> n sample rows, each touching a few neighbouring variables (a banded sparse Jacobian).
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>

#include "pemo/solvers/registry.hpp"

namespace {

using pemo::solvers::SparseEntry;

// min sum (x_i - target_i)^2 + sum (x_{i+1} - x_i)^4 with |average of 4 neighbours| <= 0.8 at
// K sample rows; the target leaves the band in the middle so many rows are active.
class BandedProblem final : public pemo::solvers::NlpProblem {
 public:
  BandedProblem(int n, int rowsPerVariable) : n_(n), m_(n * rowsPerVariable - 3 * rowsPerVariable) {
    for (int r = 0; r < m_; ++r) {
      const int first = r / rowsPerVariable;
      for (int k = 0; k < 4; ++k) structure_.push_back({r, first + k});
    }
  }
  int numVariables() const override { return n_; }
  int numConstraints() const override { return m_; }
  Eigen::VectorXd variableLower() const override { return Eigen::VectorXd::Constant(n_, -2); }
  Eigen::VectorXd variableUpper() const override { return Eigen::VectorXd::Constant(n_, 2); }
  Eigen::VectorXd constraintLower() const override { return Eigen::VectorXd::Constant(m_, -0.8); }
  Eigen::VectorXd constraintUpper() const override { return Eigen::VectorXd::Constant(m_, 0.8); }
  Eigen::VectorXd initialGuess() const override { return Eigen::VectorXd::Zero(n_); }
  std::vector<SparseEntry> jacobianStructure() const override { return structure_; }

  void evalValues(const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) override {
    f = 0.0;
    for (int i = 0; i < n_; ++i) f += std::pow(x[i] - target(i), 2);
    for (int i = 0; i + 1 < n_; ++i) f += std::pow(x[i + 1] - x[i], 4);
    for (int r = 0; r < m_; ++r) {
      const int first = structure_[4 * static_cast<std::size_t>(r)].col;
      c[r] = 0.25 * (x[first] + x[first + 1] + x[first + 2] + x[first + 3]);
    }
  }
  void evalDerivatives(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                       Eigen::Ref<Eigen::VectorXd> jac) override {
    for (int i = 0; i < n_; ++i) g[i] = 2 * (x[i] - target(i));
    for (int i = 0; i + 1 < n_; ++i) {
      const double d = 4 * std::pow(x[i + 1] - x[i], 3);
      g[i + 1] += d;
      g[i] -= d;
    }
    jac.setConstant(0.25);
  }

 private:
  double target(int i) const { return 1.5 * std::sin(M_PI * i / (n_ - 1)); }

  int n_;
  int m_;
  std::vector<SparseEntry> structure_;
};

// linearSolver: Ipopt's ipopt.linear_solver, or nullptr for pemo's default.
void solveBanded(benchmark::State& state, const char* solverName, const char* linearSolver) {
  const int n = static_cast<int>(state.range(0));
  auto solver = pemo::solvers::makeSolver(solverName);
  pemo::solvers::SolverOptions options;
  if (linearSolver != nullptr) options.backendOptions["ipopt.linear_solver"] = linearSolver;
  pemo::solvers::SolveResult result;
  for (auto _ : state) {
    BandedProblem problem(n, 5);
    result = solver->solve(problem, options);
    benchmark::DoNotOptimize(result.objective);
  }
  if (!result.success()) state.SkipWithError(pemo::solvers::toString(result.status));
  state.counters["iterations"] = result.iterations;
  state.counters["value_calls"] = result.evaluations.valueCalls;
  state.counters["rows"] = 5 * n - 15;
}

}  // namespace

BENCHMARK_CAPTURE(solveBanded, slsqp, "slsqp", nullptr)
    ->Arg(20)
    ->Arg(60)
    ->Unit(benchmark::kMillisecond);
// Ipopt with pemo's LDLᵀ (its default) and with MUMPS, for the ratio in one run.
BENCHMARK_CAPTURE(solveBanded, ipopt, "ipopt", nullptr)
    ->Arg(20)
    ->Arg(60)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(solveBanded, ipopt_mumps, "ipopt", "mumps")
    ->Arg(20)
    ->Arg(60)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(solveBanded, mma, "mma", nullptr)->Arg(20)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
