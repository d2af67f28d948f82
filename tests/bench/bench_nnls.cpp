// The certificate's sign-constrained least squares at the sizes the real robots produce (a
// time-optimal SLSQP run's end point: n ~ 140 variables, several hundred active rows each
// touching one spline segment of every joint and t_f), with the column-updated QR against the
// plain algorithm that refactorizes the passive matrix at every step.
#include <benchmark/benchmark.h>

#include "../solvers/nnls_reference.hpp"
#include "nnls/nnls.hpp"

namespace {

using pemo::solvers::test::CertificateShape;

// Arguments: variables, signed rows (29 nonzeros each: 4 control points × 7 joints + t_f).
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
    ->Args({100, 100})
    ->Args({140, 300})
    ->Args({160, 600})
    ->Unit(benchmark::kMillisecond);

void BM_SignConstrainedLeastSquaresRefactorizing(benchmark::State& state) {
  const CertificateShape s = shapeOf(state);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        pemo::solvers::test::referenceSignConstrainedLeastSquares(s.A, s.b, s.free));
}
BENCHMARK(BM_SignConstrainedLeastSquaresRefactorizing)
    ->Args({100, 100})
    ->Args({140, 300})
    ->Args({160, 600})
    ->Unit(benchmark::kMillisecond);

}  // namespace
