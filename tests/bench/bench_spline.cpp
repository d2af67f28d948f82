// Cost of evaluating a joint trajectory on K samples once the basis matrices exist: O(K (p + 1))
// per joint, so the time per sample (items_per_second) should not depend on K.

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>

#include "pemo/spline/joint_trajectory.hpp"
#include "pemo/spline/sampled_basis.hpp"

namespace {

using pemo::spline::BSplineBasis;
using pemo::spline::JointTrajectory;
using pemo::spline::SampledBasis;

constexpr int kJoints = 3;

JointTrajectory paperTrajectory(const BSplineBasis& basis) {
  Eigen::MatrixXd D(kJoints, basis.numControlPoints());
  for (int i = 0; i < kJoints; ++i) {
    for (int j = 0; j < D.cols(); ++j) D(i, j) = std::sin(0.3 * j + i);
  }
  return JointTrajectory(basis, D, 0.83);
}

// q, q̇, q̈ of all joints on the grid (what every NLP evaluation does).
void BM_SplineEvaluateGrid(benchmark::State& state) {
  const int samples = static_cast<int>(state.range(0));
  const BSplineBasis basis(static_cast<int>(state.range(1)), 20);
  const SampledBasis grid =
      pemo::spline::sampleBasis(basis, Eigen::VectorXd::LinSpaced(samples, 0, 1));
  const JointTrajectory trajectory = paperTrajectory(basis);
  Eigen::MatrixXd q(kJoints, samples), qd(kJoints, samples), qdd(kJoints, samples);
  for (auto _ : state) {
    trajectory.evaluate(grid, q, qd, qdd);
    benchmark::DoNotOptimize(q.data());
    benchmark::DoNotOptimize(qd.data());
    benchmark::DoNotOptimize(qdd.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * samples * kJoints);
  state.counters["ns_per_sample_joint"] = benchmark::Counter(
      static_cast<double>(samples * kJoints),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SplineEvaluateGrid)
    ->ArgNames({"K", "p"})
    ->ArgsProduct({{100, 1000, 10000}, {4}})
    ->ArgsProduct({{1000}, {2, 7}});

// Building the grid matrices: done once per problem, reported for scale. Large K looks slower
// per sample only because each iteration's fresh multi-MB allocation is page-faulted in by the
// allocator (with MALLOC_MMAP_THRESHOLD_=100000000 the rate is the same for every K).
void BM_SplineSampleBasis(benchmark::State& state) {
  const int samples = static_cast<int>(state.range(0));
  const BSplineBasis basis(4, 20);
  const Eigen::VectorXd taus = Eigen::VectorXd::LinSpaced(samples, 0, 1);
  for (auto _ : state) {
    SampledBasis grid = pemo::spline::sampleBasis(basis, taus);
    benchmark::DoNotOptimize(grid.N.data());
  }
  state.SetItemsProcessed(state.iterations() * samples);
}
BENCHMARK(BM_SplineSampleBasis)->ArgName("K")->Arg(100)->Arg(1000)->Arg(10000);

}  // namespace

BENCHMARK_MAIN();
