// The certificate's sign-constrained least squares at the sizes the real robots produce, with
// the column-updated QR against the plain algorithm that refactorizes the passive matrix at
// every step. Counted on examples/robots with SLSQP: ur5_time_optimal 97 variables and up to
// 543 columns (110 on average), panda_time_optimal and panda_pick 113 and up to 751 (180-240
// on average); each row touches one spline segment of every joint, and t_f.
#include <benchmark/benchmark.h>

#include "../solvers/nnls_reference.hpp"
#include "nnls/nnls.hpp"

namespace {

using pemo::solvers::test::CertificateShape;

// Arguments: variables, signed rows (4 control points × 7 joints and t_f each), and a bound
// column on every tenth variable.
CertificateShape shapeOf(const benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int rows = static_cast<int>(state.range(1));
  return pemo::solvers::test::certificateShape(n, rows, 28, n / 10, 0, 42);
}

void BM_SignConstrainedLeastSquares(benchmark::State& state) {
  const CertificateShape s = shapeOf(state);
  for (auto _ : state)
    benchmark::DoNotOptimize(pemo::solvers::detail::signConstrainedLeastSquares(s.A, s.b, s.free));
}
BENCHMARK(BM_SignConstrainedLeastSquares)
    ->Args({97, 110})
    ->Args({113, 240})
    ->Args({113, 700})
    ->Unit(benchmark::kMillisecond);

void BM_SignConstrainedLeastSquaresRefactorizing(benchmark::State& state) {
  const CertificateShape s = shapeOf(state);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        pemo::solvers::test::referenceSignConstrainedLeastSquares(s.A, s.b, s.free));
}
BENCHMARK(BM_SignConstrainedLeastSquaresRefactorizing)
    ->Args({97, 110})
    ->Args({113, 240})
    ->Args({113, 700})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
