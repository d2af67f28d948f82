// factor() and solve() of the sparse LDLᵀ (solvers/src/ldl) against Eigen: positive definite,
// indefinite, saddle-point and Ipopt's KKT matrices, every pivot tolerance, the triplet
// conventions, and singular matrices.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <ostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "ldl/kkt_ldl.hpp"
#include "ldl_test_support.hpp"

namespace pemo::solvers::ldl::test {
namespace {

// =============================================================================================
// factor() and solve() against Eigen

// Positive definite matrices: the inertia is all positive, and the solves must be accurate.
// Sizes 1 to 200, every triplet layout and both bases (Ipopt passes one triangle counted from 1).
TEST(LdlFactor, SolvesSparsePositiveDefiniteMatrices) {
  unsigned seed = 20;
  for (int n : {1, 2, 5, 40, 200})
    for (bool dominant : {true, false})
      for (int layout = 0; layout < 4; ++layout) {
        const Case c = spdCase(n, dominant, static_cast<Layout>(layout), layout % 2, ++seed);
        ASSERT_EQ(spectrumOf(denseOf(c.in)).negative, 0) << "test construction";
        expectFactorsAndSolves(c);
      }
}

// Symmetric indefinite matrices with random signs on a weighted diagonal: dominant ones (the
// count is the negative diagonal entries), weakly dominant ones (0.3: real pivoting, Eigen's
// count), and diagonal ones (no off-diagonal entries at all), sizes 1 to 200.
TEST(LdlFactor, SolvesRandomIndefiniteMatrices) {
  unsigned seed = 40;
  for (int n : {1, 2, 5, 40, 200})
    for (double weight : {1.0, 0.3})
      for (double density : {0.0, 0.1, 0.3}) {
        ++seed;
        expectFactorsAndSolves(
            indefiniteCase(n, weight, density, static_cast<Layout>(seed % 4), seed % 2, seed));
      }
}

// [0 Bᵀ; B 0] has a zero diagonal: no 1 x 1 pivot passes the threshold test before an update,
// so the factorization needs 2 x 2 pivots or delays, and its inertia is exactly h negative.
// Taking neither would mean a zero 1 x 1 pivot; a delayed first pivot brings at least its
// parent to the dense block, hence 2·twoByTwo + dense ≥ 2.
TEST(LdlFactor, SolvesSaddlePointsWithAZeroDiagonal) {
  unsigned seed = 60;
  for (int h : {1, 2, 5, 20, 100})
    for (bool diagonal : {true, false}) {
      const Factorization f = expectFactorsAndSolves(saddleCase(h, diagonal, ++seed));
      EXPECT_GE(2 * f.info.twoByTwo + f.info.dense, 2) << describe(f.info);
      recordPivots("saddle h " + std::to_string(h) + (diagonal ? " diag" : ""), f);
    }
}

/// −T with T tridiagonal, diagonal alternating 0.01 and 10, off-diagonal 0.1 (times U(0.5, 1)):
/// T is definite (its pivots settle near 0.009 and 9), so −T has n negative eigenvalues.
Case negativeTridiagonalCase(int n, unsigned seed) {
  std::mt19937 rng(seed);
  SymMatrix S;
  S.n = n;
  for (int i = 0; i < n; ++i) {
    S.add(i, i, i % 2 == 0 ? -0.01 : -10.0);
    if (i + 1 < n) S.add(i + 1, i, -0.1 * uniform(rng, 0.5, 1.0));
  }
  Case c{"negative tridiagonal n " + std::to_string(n), toInput(S), n, 0.5};
  const Spectrum s = spectrumOf(denseOf(c.in));
  EXPECT_GT(s.separation, kReliable);
  EXPECT_EQ(s.negative, n) << "test construction";
  return c;
}

// Negative definite matrices: every eigenvalue counts. In the tridiagonal one at tolerance 0.5
// the small 1 x 1 pivots fail (0.01 < 0.5 x 0.1) and pair with their parents into 2 x 2 pivots
// that are negative definite (det > 0, negative diagonal), the one kind of 2 x 2 pivot that
// brings two negative eigenvalues; KKT and saddle-point pivots all have det < 0.
TEST(LdlFactor, CountsBothEigenvaluesOfNegativeDefinitePivots) {
  for (int n : {2, 3, 10, 41}) {
    const Factorization f = expectFactorsAndSolves(negativeTridiagonalCase(n, 210 + n));
    recordPivots("tridiagonal n " + std::to_string(n), f);
  }
  unsigned seed = 220;
  for (int n : {5, 40, 200}) {
    Case c = spdCase(n, false, Layout::Mixed, 1, ++seed);
    for (double& v : c.in.values) v = -v;
    c.name = "negated " + c.name;
    c.negative = n;
    c.tolerance = 0.5;
    expectFactorsAndSolves(c);
  }
}

// factor() must be right for any order it is given, not only AMD's: natural,
// reversed and random orders bring more fill and other pivots fail the threshold test.
TEST(LdlFactor, IsCorrectForAnyEliminationOrder) {
  std::mt19937 rng(70);
  const Case cases[] = {
      indefiniteCase(40, 0.3, 0.1, Layout::Lower, 0, 71), saddleCase(10, true, 72),
      kktCase({10, 30, 2, 0.0, Hessian::Banded, Regime::NearConvergence, 73}),
      kktCase({10, 30, 2, 1e-8, Hessian::Indefinite, Regime::NearConvergence, 74})};
  for (const Case& c : cases) {
    std::vector<int> reversed = naturalOrder(c.in.n);
    std::reverse(reversed.begin(), reversed.end());
    for (const std::vector<int>& order :
         {naturalOrder(c.in.n), reversed, randomPermutation(c.in.n, rng),
          randomPermutation(c.in.n, rng)})
      expectFactorsAndSolves(c, kDelayed, order);
  }
}

// Ipopt's augmented system over the regimes an interior-point method meets: moderate Σ early on,
// and near convergence a few active rows (Σs 1e8..1e10) among inactive ones (Σs 1e-9..1e-6),
// where 1 x 1 slack pivots fail the threshold test; δ = 0 and 1e-8; with and without equality
// rows; W diagonal, banded definite, or banded with a few negative eigenvalues. The solves are
// judged by their backward error (the matrix can have a condition number near 1e20) and the
// inertia by Sylvester's law (definite W) or the block reduction counted by Eigen.
struct KktCase {
  int nx, rowsPerX;
  double delta;
  Hessian hessian;
  Regime regime;
  bool equalities;
};

std::vector<KktCase> kktCases() {
  std::vector<KktCase> cases;
  for (int nx : {10, 25, 50})
    for (int rowsPerX : {3, 10})
      for (double delta : {0.0, 1e-8})
        for (Hessian h : {Hessian::Diagonal, Hessian::Banded, Hessian::Indefinite})
          for (Regime r : {Regime::Moderate, Regime::NearConvergence})
            for (bool eq : {false, true}) cases.push_back({nx, rowsPerX, delta, h, r, eq});
  return cases;
}

void PrintTo(const KktCase& c, std::ostream* out) {
  *out << "nx " << c.nx << ", " << c.rowsPerX << " rows per x, delta " << c.delta << ", "
       << kHessianNames[static_cast<int>(c.hessian)]
       << (c.regime == Regime::Moderate ? ", moderate" : ", near convergence")
       << (c.equalities ? ", equalities" : "");
}

KktSpec specOf(const KktCase& c) {
  const unsigned seed = static_cast<unsigned>(
      c.nx * 7919 + c.rowsPerX * 104729 + static_cast<int>(c.hessian) * 31 +
      static_cast<int>(c.regime) * 17 + (c.equalities ? 3 : 0) + (c.delta > 0 ? 5 : 0));
  return {c.nx, c.rowsPerX * c.nx, c.equalities ? c.nx / 5 : 0, c.delta, c.hessian, c.regime, seed};
}

std::string kktName(const ::testing::TestParamInfo<KktCase>& info) {
  const KktCase& c = info.param;
  return "nx" + std::to_string(c.nx) + "_m" + std::to_string(c.rowsPerX * c.nx) +
         (c.delta > 0 ? "_delta" : "_nodelta") + "_" + kHessianNames[static_cast<int>(c.hessian)] +
         (c.regime == Regime::Moderate ? "_moderate" : "_near") + (c.equalities ? "_eq" : "");
}

class LdlKkt : public ::testing::TestWithParam<KktCase> {};

TEST_P(LdlKkt, FactorsWithTheExpectedInertiaAndSolves) {
  const KktSpec spec = specOf(GetParam());
  const Case c = kktCase(spec, static_cast<Layout>(spec.seed % 4));
  if (c.in.n <= 300) {  // a direct eigensolve, where affordable and reliable, must agree
    const Spectrum direct = spectrumOf(denseOf(c.in));
    if (direct.separation > kReliable) {
      ASSERT_EQ(direct.negative, c.negative) << "test construction: reference inertia";
    }
  }
  const Factorization f = expectFactorsAndSolves(c);
  recordPivots("pivots", f);
}

INSTANTIATE_TEST_SUITE_P(Ipopt, LdlKkt, ::testing::ValuesIn(kktCases()), kktName);

// The same matrices at pivot tolerances from Ipopt's 1e-8 to 0.5 must all solve to the bound
// with the same inertia. How the pivots change (2 x 2 pivots, dense block) need not be monotone
// in the tolerance, so it is recorded, not asserted.
TEST(LdlPivotTolerance, EveryToleranceSolvesTheSameMatrices) {
  const Case cases[] = {
      kktCase({25, 250, 0, 0.0, Hessian::Banded, Regime::NearConvergence, 80}),
      kktCase({25, 75, 5, 0.0, Hessian::Indefinite, Regime::NearConvergence, 81}),
      kktCase({50, 150, 10, 1e-8, Hessian::Diagonal, Regime::NearConvergence, 82}),
      saddleCase(20, true, 83),
      indefiniteCase(100, 0.3, 0.1, Layout::Lower, 0, 84),
      spdCase(100, false, Layout::Lower, 0, 85)};
  for (const Case& base : cases) {
    for (double tolerance : {1e-8, 1e-4, 1e-2, 0.1, 0.5}) {
      Case c = base;
      c.tolerance = tolerance;
      std::ostringstream key;
      key << base.name << " tol " << tolerance;
      c.name = key.str();
      recordPivots(key.str(), expectFactorsAndSolves(c));
    }
  }
}

// =============================================================================================
// Triplet conventions

// The header's triplet rules entry by entry: (i, j) and (j, i) name one entry, so parts in both
// triangles sum (MA27's convention), diagonal duplicates sum, out-of-range triplets are ignored;
// base 0 and base 1 (where index 0 is out of range). A = [2 1; 1 −3] is solved exactly enough
// to compare with its inverse.
TEST(LdlTriplets, PartsInBothTrianglesSumAndOutOfRangeTripletsAreIgnored) {
  for (int base : {0, 1}) {
    SCOPED_TRACE("base " + std::to_string(base));
    Input in;
    in.n = 2;
    in.base = base;
    in.push(0, 0, 2.0);
    in.push(1, 0, 0.5);
    in.push(0, 1, 0.5);
    in.push(1, 1, -1.0);
    in.push(1, 1, -2.0);
    in.push(2, 0, 1e30);
    in.push(-1, 1, 1e30);
    in.push(0, 5, 1e30);
    Eigen::Matrix2d A;
    A << 2, 1, 1, -3;
    ASSERT_TRUE(denseOf(in).isApprox(A, 0.0)) << "test construction";
    const Factorization f = factorize(in, kTolerance);
    ASSERT_EQ(f.info.status, FactorStatus::Ok) << describe(f.info);
    EXPECT_EQ(f.info.negative, 1);
    const Eigen::Vector2d b(1.0, 2.0);
    const Eigen::Vector2d x = solveWith(f, b);
    EXPECT_LE((x - A.inverse() * b).lpNorm<Eigen::Infinity>(), 1e-15 * 10);
  }
}

// One matrix in every layout and base, with out-of-range triplets mixed in: each must give the
// same inertia and solve to the bound (the reference is built from the triplets themselves).
TEST(LdlTriplets, EveryLayoutAndBaseGivesTheSameMatrix) {
  std::mt19937 rng(90);
  const Kkt k = randomKkt({10, 30, 2, 0.0, Hessian::Indefinite, Regime::Moderate, 91});
  const int negative = expectedNegative(k);
  for (int layout = 0; layout < 4; ++layout)
    for (int base : {0, 1}) {
      Case c{"kkt " + std::string(kLayoutNames[layout]) + " base " + std::to_string(base),
             toInput(assemble(k), static_cast<Layout>(layout), base, 92 + layout), negative,
             kIpoptTolerance};
      addOutOfRange(c.in, rng);
      expectFactorsAndSolves(c);
    }
}

// =============================================================================================
// Singular matrices

// An index in no triplet is a zero row and column; so is one whose triplets all hold zero. Its
// pivot is exactly zero whatever the order and the updates (they all multiply zeros): status
// Singular, and rank n − (number of such rows), since the rest is well conditioned.
TEST(LdlSingular, ZeroRowsAreExactZeroPivots) {
  for (bool keepPattern : {false, true}) {
    for (const std::vector<int>& rows : {std::vector<int>{17}, std::vector<int>{0, 13, 39}}) {
      for (int kind = 0; kind < 2; ++kind) {
        const Case base = kind == 0 ? spdCase(40, true, Layout::Lower, 0, 100)
                                    : indefiniteCase(40, 1.0, 0.1, Layout::Lower, 0, 101);
        SymMatrix S = fromDense(denseOf(base.in));
        const Input in = toInput(zeroRows(S, rows, keepPattern), Layout::Mixed, 1, 102);
        SCOPED_TRACE(base.name + (keepPattern ? ", explicit zeros" : ", no triplets") + ", " +
                     std::to_string(rows.size()) + " zero rows");
        const Factorization f = factorize(in, kTolerance);
        EXPECT_EQ(f.info.status, FactorStatus::Singular) << describe(f.info);
        EXPECT_EQ(f.info.rank, 40 - static_cast<int>(rows.size())) << describe(f.info);
      }
    }
  }
  // n = 1: an empty pattern, and a stored zero.
  for (bool stored : {false, true}) {
    Input in;
    in.n = 1;
    if (stored) in.push(0, 0, 0.0);
    const Factorization f = factorize(in, kTolerance);
    EXPECT_EQ(f.info.status, FactorStatus::Singular) << describe(f.info);
    EXPECT_EQ(f.info.rank, 0) << describe(f.info);
  }
}

// A KKT system with two equality rows whose Jacobian rows are numerically zero (the pattern keeps
// them, as Ipopt's does) and δ = 0 has two exact zero rows: status Singular, rank n − 2.
TEST(LdlSingular, ZeroConstraintRowsOfAKktSystem) {
  Kkt k = randomKkt({20, 60, 4, 0.0, Hessian::Banded, Regime::NearConvergence, 110});
  k.Jc.row(1).setZero();
  k.Jc.row(3).setZero();
  const Input in = toInput(assemble(k), Layout::Lower, 1);
  const Factorization f = factorize(in, kIpoptTolerance);
  EXPECT_EQ(f.info.status, FactorStatus::Singular) << describe(f.info);
  EXPECT_EQ(f.info.rank, in.n - 2) << describe(f.info);
}

// Two identical equality rows make the KKT matrix exactly singular. In general rounding turns the
// zero pivot into a tiny one; here the dependent block [2 1 1; 1 0 0; 1 0 0] (one variable, two
// unit rows) is exact in floating point under any pivoting, and sits next to a nonsingular KKT
// system it does not couple to: status Singular, rank n − 1.
TEST(LdlSingular, IdenticalUnitConstraintRowsAreAnExactZeroPivot) {
  const Kkt k = randomKkt({10, 30, 2, 0.0, Hessian::Banded, Regime::Moderate, 120});
  SymMatrix S = assemble(k);
  const int x = S.n;
  S.n += 3;
  S.add(x, x, 2.0);
  S.add(x + 1, x, 1.0);
  S.add(x + 2, x, 1.0);
  S.add(x + 1, x + 1, 0.0);
  S.add(x + 2, x + 2, 0.0);
  for (const std::vector<int>& order : std::vector<std::vector<int>>{{}, naturalOrder(S.n)}) {
    const Input in = toInput(S, Layout::Lower, 1);
    const Factorization f = factorize(in, kIpoptTolerance, kDelayed, order);
    EXPECT_EQ(f.info.status, FactorStatus::Singular) << describe(f.info);
    EXPECT_EQ(f.info.rank, S.n - 1) << describe(f.info);
  }
}

// Two identical equality rows with generic values (nx = 20, W definite, no slacks, δ = 0): the
// matrix has nx positive, mc − 1 negative and one zero eigenvalue. Rounding decides whether the
// pivot comes out exactly zero (Singular, rank < n) or tiny with either sign (Ok with mc − 1 or
// mc negative); nothing else is right.
TEST(LdlSingular, IdenticalGenericConstraintRowsAreSingularOrTiny) {
  Kkt k = randomKkt({20, 0, 6, 0.0, Hessian::Banded, Regime::Moderate, 130});
  k.Jc.row(5) = k.Jc.row(2);
  k.startC[5] = k.startC[2];
  const Input in = toInput(assemble(k), Layout::Lower, 1);
  const Factorization f = factorize(in, kIpoptTolerance);
  ::testing::Test::RecordProperty("outcome", describe(f.info));
  if (f.info.status == FactorStatus::Singular) {
    EXPECT_LT(f.info.rank, in.n);
  } else {
    ASSERT_EQ(f.info.status, FactorStatus::Ok) << describe(f.info);
    EXPECT_TRUE(f.info.negative == k.mc - 1 || f.info.negative == k.mc) << describe(f.info);
  }
}

}  // namespace
}  // namespace pemo::solvers::ldl::test
