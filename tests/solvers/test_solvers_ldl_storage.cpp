// The storage protocol of the sparse LDLᵀ (solvers/src/ldl): factorSizes() and the retry on
// NeedMoreDoubles / NeedMoreInts, guard zones, refactoring in the same arrays as Ipopt does, and
// what solve() needs.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "ldl/kkt_ldl.hpp"
#include "ldl/symbolic.hpp"
#include "ldl_test_support.hpp"

namespace pemo::solvers::ldl::test {
namespace {

/// The number of ancestors of v in the elimination tree `parent`.
int ancestorCount(const std::vector<int>& parent, int v) {
  int count = 0;
  for (int p = parent[v]; p >= 0; p = parent[p]) ++count;
  return count;
}

/// A cycle 0-1-2-…-(n-1)-0. With `bad` set, node 0 has a zero diagonal and a stored zero entry to
/// node 1 — its parent under the natural order — so neither its 1 x 1 pivot nor the 2 x 2 pivot
/// with its parent is usable: it must move, with all its ancestors (every node), to the dense
/// block. The matrix is nonsingular with one negative eigenvalue (the Schur complement of the
/// dominant rest is −(M⁻¹)ₙₙ). Unset, the same pattern holds a dominant definite matrix.
Case cycleCase(int n, bool bad, unsigned seed = 5) {
  std::mt19937 rng(seed);
  SymMatrix S;
  S.n = n;
  S.add(0, 0, bad ? 0.0 : 4.0);
  S.add(1, 0, bad ? 0.0 : uniform(rng, -1.0, 1.0));
  S.add(n - 1, 0, 1.0);
  for (int i = 1; i < n; ++i) {
    S.add(i, i, 3.5 + uniform(rng, 0.0, 1.0));
    if (i + 1 < n) S.add(i + 1, i, uniform(rng, -1.0, 1.0));
  }
  Case c{std::string("cycle n ") + std::to_string(n) + (bad ? " delaying" : " definite"),
         toInput(S), bad ? 1 : 0, kTolerance};
  const Spectrum s = spectrumOf(denseOf(c.in));
  EXPECT_GT(s.separation, kReliable);
  EXPECT_EQ(s.negative, c.negative) << "test construction";
  return c;
}

// =============================================================================================
// Storage

// The protocol Ipopt relies on: factorSizes(delayed = 0) leaves no room for delayed pivots, so
// on a matrix that must delay factor() asks for more (required > given); growing the array it
// names and factoring again ends in success (each request doubles the dense block, so it may
// take several), and the failed pivot sits in the dense block with all its ancestors (here:
// every node).
TEST(LdlStorage, AsksForMoreWhenPivotsAreDelayedAndSucceedsWithIt) {
  for (int n : {12, 30, 100}) {
    const Case c = cycleCase(n, true);
    SCOPED_TRACE(c.name);
    const std::vector<int> order = naturalOrder(n);
    Factorization f = prepare(c.in, 0, order);
    const FactorInfo first = factorOnce(f, c.in, kTolerance);
    ASSERT_TRUE(first.status == FactorStatus::NeedMoreDoubles ||
                first.status == FactorStatus::NeedMoreInts)
        << describe(first);
    const bool doubles = first.status == FactorStatus::NeedMoreDoubles;
    EXPECT_GT(first.required, doubles ? f.sizes.doubles : f.sizes.ints);
    doubles ? f.doubles.reset(first.required, 0.0) : f.ints.reset(first.required, 0);
    factorWithRetry(f, c.in, kTolerance);
    ASSERT_EQ(f.info.status, FactorStatus::Ok) << describe(f.info);
    EXPECT_LE(f.calls, kMaxCalls);
    EXPECT_EQ(f.info.negative, 1);
    const int delayed = 1 + ancestorCount(eliminate(graphOf(c.in), order).parent, 0);
    EXPECT_GE(f.info.dense, delayed) << describe(f.info);
    expectSolves(denseOf(c.in), f, 140);
    recordPivots(c.name, f);
  }
}

// A too-small array is never written past its end, whatever it is short of: factor() either
// succeeds (and the solves are right) or asks for more than it was given, and the retry from
// there succeeds.
TEST(LdlStorage, NeverWritesPastTooSmallArrays) {
  const Case cases[] = {cycleCase(30, true), spdCase(40, false, Layout::Lower, 0, 150),
                        kktCase({10, 30, 2, 0.0, Hessian::Banded, Regime::NearConvergence, 151})};
  for (const Case& c : cases) {
    for (double fd : {0.0, 0.3, 0.7, 1.0})
      for (double fi : {0.0, 0.3, 0.7, 1.0})
        for (int less : {0, 1}) {
          SCOPED_TRACE(c.name + " doubles x " + std::to_string(fd) + " ints x " +
                       std::to_string(fi) + " minus " + std::to_string(less));
          Factorization f = prepare(c.in, 0);
          const long doubles = std::max(0L, static_cast<long>(fd * f.sizes.doubles) - less);
          const long ints = std::max(0L, static_cast<long>(fi * f.sizes.ints) - less);
          f.doubles.reset(doubles, 0.0);
          f.ints.reset(ints, 0);
          const FactorInfo info = factorOnce(f, c.in, c.tolerance);
          EXPECT_NE(info.status, FactorStatus::Singular) << describe(info);
          if (info.status == FactorStatus::NeedMoreDoubles) {
            EXPECT_GT(info.required, doubles);
          }
          if (info.status == FactorStatus::NeedMoreInts) {
            EXPECT_GT(info.required, ints);
          }
          if (info.status == FactorStatus::Ok) expectSolves(denseOf(c.in), f, 152);
          factorWithRetry(f, c.in, c.tolerance);
          ASSERT_EQ(f.info.status, FactorStatus::Ok) << describe(f.info);
          EXPECT_EQ(f.info.negative, c.negative);
          expectSolves(denseOf(c.in), f, 153);
        }
  }
}

// An empty matrix factors in the storage factorSizes names and not one int more (a review found
// the header written one past an array one int short), and its solve touches nothing.
TEST(LdlStorage, AnEmptyMatrixStaysInsideItsArrays) {
  const Triplets empty{0, 0, nullptr, nullptr, 0};
  const std::vector<int> order = amdOrder(empty);
  ASSERT_TRUE(order.empty());
  const Sizes sizes = factorSizes(empty, order.data(), 0);
  for (long less : {1L, 0L}) {
    SCOPED_TRACE("ints given: " + std::to_string(sizes.ints - less));
    Guarded<double> doubles(sizes.doubles, 0.0);
    Guarded<int> ints(sizes.ints - less, 0);
    const FactorInfo info = factor(empty, nullptr, order.data(), kIpoptTolerance, doubles.data(),
                                   doubles.count(), ints.data(), ints.count());
    EXPECT_TRUE(ints.intact()) << "factor() wrote past the ints";
    EXPECT_TRUE(doubles.intact()) << "factor() wrote past the doubles";
    if (less == 1) {
      EXPECT_EQ(info.status, FactorStatus::NeedMoreInts);
      EXPECT_GE(info.required, sizes.ints);
      continue;
    }
    ASSERT_EQ(info.status, FactorStatus::Ok);
    EXPECT_EQ(info.rank, 0);
    solve(doubles.data(), ints.data(), nullptr, nullptr);
  }
}

// More `delayed` never asks for less storage, and delayed = n leaves room for every pivot in the
// dense block, so any values on the pattern factor in one call: how Ipopt can size its arrays
// once and never retry.
TEST(LdlStorage, RoomForEveryPivotNeedsNoRetry) {
  const Case cases[] = {cycleCase(30, true),
                        cycleCase(30, false),
                        saddleCase(10, false, 160),
                        indefiniteCase(40, 0.3, 0.1, Layout::Lower, 0, 161),
                        kktCase({10, 30, 2, 0.0, Hessian::Banded, Regime::NearConvergence, 162}),
                        kktCase({25, 250, 0, 0.0, Hessian::Banded, Regime::NearConvergence, 163})};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::vector<int> order = amdOrder(c.in.pattern());
    ASSERT_TRUE(isPermutation(order, c.in.n));
    Sizes previous{0, 0};
    for (int delayed : {0, 1, 4, c.in.n / 2, c.in.n}) {
      const Sizes s = factorSizes(c.in.pattern(), order.data(), delayed);
      EXPECT_GE(s.doubles, previous.doubles) << "delayed " << delayed;
      EXPECT_GE(s.ints, previous.ints) << "delayed " << delayed;
      previous = s;
    }
    for (const std::vector<int>& o : {order, naturalOrder(c.in.n)}) {
      Factorization f = prepare(c.in, c.in.n, o);
      const FactorInfo info = factorOnce(f, c.in, 0.5);
      EXPECT_EQ(info.status, FactorStatus::Ok) << describe(info);
    }
  }
}

// factor() writes everything it later reads: what its arrays held before (zeros, NaN, indices,
// another factorization) changes nothing, to the last bit.
TEST(LdlStorage, ResultsDoNotDependOnWhatTheArraysHeld) {
  const Case cases[] = {cycleCase(30, true), kktCase({10, 30, 2, 0.0, Hessian::Indefinite,
                                                      Regime::NearConvergence, 170})};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(c.in.n, -1.0, 2.0);
    std::vector<Eigen::VectorXd> solutions;
    std::vector<std::string> infos;
    auto run = [&](Factorization& f) {
      const FactorInfo info = factorOnce(f, c.in, c.tolerance);
      ASSERT_EQ(info.status, FactorStatus::Ok) << describe(info);
      infos.push_back(describe(info));
      solutions.push_back(solveWith(f, b));
    };
    Factorization f = prepare(c.in, c.in.n);
    const long nd = f.doubles.count(), ni = f.ints.count();
    f.doubles.reset(nd, 0.0);
    f.ints.reset(ni, 0);
    run(f);
    f.doubles.reset(nd, std::numeric_limits<double>::quiet_NaN());
    f.ints.reset(ni, c.in.n - 1);
    run(f);
    Input other = c.in;  // the same pattern with other values, factored first into the arrays
    for (double& v : other.values) v *= 1.5;
    ASSERT_EQ(factorOnce(f, other, c.tolerance).status, FactorStatus::Ok);
    run(f);
    for (size_t k = 1; k < solutions.size(); ++k) {
      EXPECT_EQ(infos[k], infos[0]);
      EXPECT_EQ(std::memcmp(solutions[k].data(), solutions[0].data(), sizeof(double) * c.in.n), 0)
          << "run " << k << " differs from run 0";
    }
  }
}

// =============================================================================================
// Refactorization, as Ipopt does it every iteration

// Ipopt factors new values on the same pattern every iteration into the same arrays, without
// calling amdOrder or factorSizes again. An interior-point-like sequence from moderate
// values to near convergence (Σs of the active rows growing to 1e10, of the others shrinking to
// 1e-9, δ switching on and off, W changing) must factor and solve at every step.
TEST(LdlRefactor, FollowsAnInteriorPointSequenceInTheSameStorage) {
  Kkt k = randomKkt({25, 100, 5, 0.0, Hessian::Banded, Regime::Moderate, 180});
  const Eigen::MatrixXd W0 = k.W;
  std::mt19937 rng(181);
  const std::vector<int> rows = randomPermutation(k.md, rng);
  std::vector<char> active(k.md, 0);
  for (int t = 0; t < 5; ++t) active[rows[t]] = 1;
  Input in = toInput(assemble(k), Layout::Lower, 1);
  Factorization f = prepare(in, kDelayed);
  int calls = 0;
  for (int it = 0; it <= 12; ++it) {
    SCOPED_TRACE("iteration " + std::to_string(it));
    const double t = it / 12.0;
    k.W = W0 * (1.0 + 0.2 * std::sin(it));
    for (int i = 0; i < k.md; ++i)
      k.sigmaS[i] = std::pow(10.0, active[i] ? 10.0 * t : -9.0 * t) * logUniform(rng, 0.5, 2.0);
    for (int j = 0; j < k.nx; ++j)
      k.sigmaX[j] = std::pow(10.0, -3.0 - 6.0 * t) * logUniform(rng, 0.5, 2.0);
    k.delta = it % 3 == 2 ? 1e-8 : 0.0;
    const Input next = toInput(assemble(k), Layout::Lower, 1);
    ASSERT_EQ(next.rows, in.rows);
    ASSERT_EQ(next.cols, in.cols);
    in.values = next.values;  // same pattern arrays, new values
    f.calls = 0;
    factorWithRetry(f, in, kIpoptTolerance);
    calls += f.calls;
    ASSERT_EQ(f.info.status, FactorStatus::Ok) << describe(f.info);
    EXPECT_EQ(f.info.negative, k.md + k.mc) << describe(f.info);
    expectSolves(denseOf(in), f, 182 + it);
  }
  ::testing::Test::RecordProperty("factor calls for 13 iterations", std::to_string(calls));
}

// One set of arrays serves values that need delays and values that do not, in any sequence:
// it grows when asked, and grown arrays stay valid for easier values later.
TEST(LdlRefactor, SwitchesBetweenValuesThatDelayAndValuesThatDoNot) {
  const Case good = cycleCase(30, false), bad = cycleCase(30, true);
  ASSERT_EQ(good.in.rows, bad.in.rows);
  ASSERT_EQ(good.in.cols, bad.in.cols);
  Factorization f = prepare(good.in, 0, naturalOrder(30));
  for (const Case* c : {&good, &bad, &good, &bad, &bad, &good}) {
    SCOPED_TRACE(c->name);
    factorWithRetry(f, c->in, kTolerance);
    ASSERT_EQ(f.info.status, FactorStatus::Ok) << describe(f.info);
    EXPECT_EQ(f.info.negative, c->negative);
    expectSolves(denseOf(c->in), f, 190);
  }
}

// Ipopt's slot analyses the pattern once (ldl/symbolic.hpp) and factors through the analysed
// overloads: they must ask for the same storage and give the same factorization, to the bit, as
// the triplet overloads, over a sequence of values on one pattern.
TEST(LdlRefactor, AnAnalysedPatternFactorsAsTheTripletsDo) {
  Kkt k = randomKkt({25, 100, 5, 0.0, Hessian::Indefinite, Regime::NearConvergence, 230});
  Input in = toInput(assemble(k), Layout::Split, 1, 231);
  const std::vector<int> order = amdOrder(in.pattern());
  Symbolic symbolic;
  analyse(in.pattern(), order.data(), symbolic);
  for (int delayed : {0, 4, in.n}) {
    const Sizes a = factorSizes(symbolic, delayed),
                b = factorSizes(in.pattern(), order.data(), delayed);
    EXPECT_EQ(a.doubles, b.doubles);
    EXPECT_EQ(a.ints, b.ints);
  }
  const Sizes room = factorSizes(symbolic, in.n);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(in.n, 1.0, -1.0);
  for (int it = 0; it < 4; ++it) {
    SCOPED_TRACE("values " + std::to_string(it));
    for (double& v : in.values) v *= 1.0 + 0.1 * it;
    Factorization viaTriplets = prepare(in, in.n, order), viaSymbolic = viaTriplets;
    const FactorInfo t = factorOnce(viaTriplets, in, kIpoptTolerance);
    const FactorInfo s =
        factor(symbolic, in.values.data(), kIpoptTolerance, viaSymbolic.doubles.data(),
               room.doubles, viaSymbolic.ints.data(), room.ints);
    ASSERT_EQ(t.status, FactorStatus::Ok) << describe(t);
    EXPECT_EQ(describe(s), describe(t));
    EXPECT_TRUE(viaSymbolic.doubles.intact());
    EXPECT_TRUE(viaSymbolic.ints.intact());
    const Eigen::VectorXd x = solveWith(viaTriplets, b), y = solveWith(viaSymbolic, b);
    EXPECT_EQ(std::memcmp(x.data(), y.data(), sizeof(double) * in.n), 0);
    EXPECT_LE(backwardError(denseOf(in), y, b), kBackward);
  }
}

// A pattern whose relative indices would exceed Symbolic::kRelativeLimit is analysed without
// them, and its updates search column by column instead: the same factorization, bit for bit.
TEST(LdlRefactor, UpdatesWithoutRelativeIndicesGiveTheSameFactors) {
  Kkt k = randomKkt({25, 100, 5, 0.0, Hessian::Indefinite, Regime::NearConvergence, 232});
  const Input in = toInput(assemble(k), Layout::Lower, 1, 233);
  const std::vector<int> order = amdOrder(in.pattern());
  Symbolic indexed, searching;
  analyse(in.pattern(), order.data(), indexed);
  analyse(in.pattern(), order.data(), searching);
  ASSERT_FALSE(indexed.relative.empty());
  searching.relative.clear();
  const Sizes room = factorSizes(indexed, in.n);
  Factorization a = prepare(in, in.n, order), b = a;
  const FactorInfo fa = factor(indexed, in.values.data(), kIpoptTolerance, a.doubles.data(),
                               room.doubles, a.ints.data(), room.ints);
  const FactorInfo fb = factor(searching, in.values.data(), kIpoptTolerance, b.doubles.data(),
                               room.doubles, b.ints.data(), room.ints);
  ASSERT_EQ(fa.status, FactorStatus::Ok) << describe(fa);
  EXPECT_EQ(describe(fb), describe(fa));
  EXPECT_EQ(std::memcmp(a.doubles.data(), b.doubles.data(), sizeof(double) * room.doubles), 0);
  EXPECT_EQ(std::memcmp(a.ints.data(), b.ints.data(), sizeof(int) * room.ints), 0);
}

// =============================================================================================
// solve()

// solve() reads only `doubles` and `ints`: the triplets, values and order may be gone (here
// overwritten, then freed). It leaves its storage unchanged, needs exactly n doubles of rhs and
// work (exact-size arrays, for the sanitizer builds), and gives the same answer twice.
TEST(LdlSolve, NeedsOnlyItsStorageAndExactlyNOfWork) {
  const KktSpec spec{25, 75, 5, 0.0, Hessian::Indefinite, Regime::NearConvergence, 200};
  Eigen::MatrixXd A;
  Factorization f;
  {
    auto c = std::make_unique<Case>(kktCase(spec));
    A = denseOf(c->in);
    f = factorize(c->in, c->tolerance);
    ASSERT_EQ(f.info.status, FactorStatus::Ok) << describe(f.info);
    EXPECT_EQ(f.info.negative, c->negative);
    std::fill(c->in.values.begin(), c->in.values.end(), std::numeric_limits<double>::quiet_NaN());
    std::fill(c->in.rows.begin(), c->in.rows.end(), -1);
    std::fill(c->in.cols.begin(), c->in.cols.end(), -1);
    std::fill(f.order.begin(), f.order.end(), -1);
  }
  const int n = static_cast<int>(A.rows());
  const std::vector<double> doublesBefore = f.doubles.all();
  const std::vector<int> intsBefore = f.ints.all();
  std::mt19937 rng(201);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b[i] = normal(rng);
  std::vector<Eigen::VectorXd> x;
  for (int run = 0; run < 2; ++run) {
    std::vector<double> rhs(b.data(), b.data() + n), work(n, 0.0);
    solve(f.doubles.data(), f.ints.data(), rhs.data(), work.data());
    x.push_back(Eigen::Map<const Eigen::VectorXd>(rhs.data(), n));
    EXPECT_LE(backwardError(A, x.back(), b), kBackward);
  }
  EXPECT_EQ(std::memcmp(x[0].data(), x[1].data(), sizeof(double) * n), 0);
  EXPECT_TRUE(std::memcmp(doublesBefore.data(), f.doubles.all().data(),
                          sizeof(double) * doublesBefore.size()) == 0)
      << "solve() changed doubles";
  EXPECT_TRUE(intsBefore == f.ints.all()) << "solve() changed ints";
}

}  // namespace
}  // namespace pemo::solvers::ldl::test
