// pemo's LDLᵀ (solvers/src/ldl) on a KKT system shaped like Ipopt's for the paper's tasks: 48
// variables, 800 two-sided rows each touching 12 neighbouring variables (a B-spline support),
// one row in seven active (Σs = 1e6), the others not (Σs = 1e-3). Ipopt analyses a pattern once
// per refinement round and factors and solves it several times per iteration.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "ldl/kkt_ldl.hpp"
#include "ldl/symbolic.hpp"

namespace {

using namespace pemo::solvers::ldl;

struct Kkt {
  std::vector<int> rows, cols;
  std::vector<double> values;
  Triplets triplets() const {
    return Triplets{n, static_cast<int>(values.size()), rows.data(), cols.data(), 1};
  }
  int n = 0;
};

// The augmented system [W + Σx, 0, Jᵀ; 0, Σs, -I; J, -I, 0] in Ipopt's lower-triangle triplets.
Kkt paperLikeKkt(int variables, int constraints, int width) {
  Kkt k;
  k.n = variables + 2 * constraints;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  auto add = [&](int i, int j, double v) {
    k.rows.push_back(i + 1);
    k.cols.push_back(j + 1);
    k.values.push_back(v);
  };
  for (int i = 0; i < variables; ++i) add(i, i, 1 + std::abs(u(rng)));
  for (int r = 0; r < constraints; ++r) {
    const int s = variables + r, y = variables + constraints + r;
    add(s, s, r % 7 == 0 ? 1e6 : 1e-3);
    add(y, s, -1);
    add(y, y, 0);
    const int first = r * (variables - width) / constraints;
    for (int j = first; j < first + width; ++j) add(y, j, u(rng));
  }
  return k;
}

// The pattern of Ipopt's KKT system for a point-to-point problem on a serial chain of `joints`
// joints with limited-memory Hessian: `controlPoints` per joint (the first two and last two
// fixed), degree 4 on uniform clamped knots, `samples` torque rows per joint (each joint's torque
// depends on every joint, so a row touches the free control points of every joint whose basis
// is nonzero at its time), and the velocity hull rows (consecutive control points of a joint).
Kkt chainKkt(int joints, int controlPoints, int samples) {
  constexpr int degree = 4;
  const int free = controlPoints - 4;
  const int variables = joints * free;
  auto variable = [free](int joint, int point) {
    return point < 2 || point >= free + 2 ? -1 : joint * free + point - 2;
  };
  std::vector<std::vector<int>> rowVariables;
  for (int k = 0; k < samples; ++k) {
    const double tau = double(k) / (samples - 1);
    const int span = std::min(controlPoints - 1, degree + int(tau * (controlPoints - degree)));
    std::vector<int> touched;
    for (int j = 0; j < joints; ++j) {
      for (int point = span - degree; point <= span; ++point) {
        const int v = variable(j, point);
        if (v >= 0) touched.push_back(v);
      }
    }
    for (int j = 0; j < joints; ++j) rowVariables.push_back(touched);
  }
  for (int j = 0; j < joints; ++j) {
    for (int point = 0; point + 1 < controlPoints; ++point) {
      std::vector<int> touched;
      for (int v : {variable(j, point), variable(j, point + 1)}) {
        if (v >= 0) touched.push_back(v);
      }
      if (!touched.empty()) rowVariables.push_back(touched);
    }
  }
  const int constraints = static_cast<int>(rowVariables.size());
  Kkt k;
  k.n = variables + 2 * constraints;
  auto add = [&](int i, int j) {
    k.rows.push_back(i + 1);
    k.cols.push_back(j + 1);
    k.values.push_back(1.0);
  };
  for (int i = 0; i < variables; ++i) add(i, i);
  for (int r = 0; r < constraints; ++r) {
    const int s = variables + r, y = variables + constraints + r;
    add(s, s);
    add(y, s);
    add(y, y);
    for (const int v : rowVariables[r]) add(y, v);
  }
  return k;
}

// The order's time on chains of 10 to 1000 joints (7 control points, 3 samples: the largest
// problem the sample cap admits at 1000 joints); it should grow like the pattern's nonzeros.
void orderChain(benchmark::State& state) {
  const Kkt k = chainKkt(static_cast<int>(state.range(0)), 7, 3);
  const Triplets t = k.triplets();
  for (auto _ : state) benchmark::DoNotOptimize(amdOrder(t).data());
  state.counters["rows"] = k.n;
  state.counters["nnz"] = t.nz;
  state.SetComplexityN(t.nz);
}

const Kkt& kkt() {
  static const Kkt k = paperLikeKkt(48, 800, 12);
  return k;
}

void orderKkt(benchmark::State& state) {
  const Triplets t = kkt().triplets();
  for (auto _ : state) benchmark::DoNotOptimize(amdOrder(t).data());
}

void analyseKkt(benchmark::State& state) {
  const Triplets t = kkt().triplets();
  const std::vector<int> order = amdOrder(t);
  for (auto _ : state) {
    Symbolic s;
    analyse(t, order.data(), s);
    benchmark::DoNotOptimize(s.rowIndex.data());
  }
}

struct Factored {
  Symbolic symbolic;
  std::vector<double> doubles;
  std::vector<int> ints;
  FactorInfo info;
};

Factored factored() {
  const Triplets t = kkt().triplets();
  Factored f;
  const std::vector<int> order = amdOrder(t);
  analyse(t, order.data(), f.symbolic);
  const Sizes sizes = factorSizes(f.symbolic, t.n);
  f.doubles.resize(static_cast<std::size_t>(sizes.doubles));
  f.ints.resize(static_cast<std::size_t>(sizes.ints));
  f.info =
      factor(f.symbolic, kkt().values.data(), 1e-8, f.doubles.data(),
             static_cast<long>(f.doubles.size()), f.ints.data(), static_cast<long>(f.ints.size()));
  return f;
}

void factorKkt(benchmark::State& state) {
  Factored f = factored();
  for (auto _ : state) {
    f.info = factor(f.symbolic, kkt().values.data(), 1e-8, f.doubles.data(),
                    static_cast<long>(f.doubles.size()), f.ints.data(),
                    static_cast<long>(f.ints.size()));
    benchmark::DoNotOptimize(f.doubles.data());
  }
  if (f.info.status != FactorStatus::Ok) state.SkipWithError("factorization failed");
  state.counters["rows"] = kkt().n;
  state.counters["nnz_L"] = f.symbolic.nnz();
  state.counters["dense"] = f.info.dense;
}

void solveKkt(benchmark::State& state) {
  const Factored f = factored();
  std::vector<double> rhs(static_cast<std::size_t>(kkt().n), 1.0), work(rhs.size());
  for (auto _ : state) {
    solve(f.doubles.data(), f.ints.data(), rhs.data(), work.data());
    benchmark::DoNotOptimize(rhs.data());
  }
}

}  // namespace

BENCHMARK(orderKkt)->Unit(benchmark::kMicrosecond);
BENCHMARK(orderChain)
    ->RangeMultiplier(10)
    ->Range(10, 1000)
    ->Arg(300)
    ->Complexity()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(analyseKkt)->Unit(benchmark::kMicrosecond);
BENCHMARK(factorKkt)->Unit(benchmark::kMicrosecond);
BENCHMARK(solveKkt)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
