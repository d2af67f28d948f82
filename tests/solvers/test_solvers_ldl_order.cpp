// amdOrder of the sparse LDLᵀ (solvers/src/ldl), judged by a symbolic elimination written here
// (ldl_test_support.hpp).

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "ldl/kkt_ldl.hpp"
#include "ldl_test_support.hpp"

namespace pemo::solvers::ldl::test {
namespace {

// =============================================================================================
// amdOrder

// Everything downstream indexes through the order: it must be a permutation of 0..n-1 whatever
// the triplets look like (duplicates, either triangle, base 1, indices in no triplet,
// out-of-range triplets), and the same pattern must give the same order (reproducible runs).
TEST(LdlOrder, IsAPermutationOfAllIndicesAndDeterministic) {
  for (int n : {1, 2, 5, 40, 200}) {
    for (int variant = 0; variant < 4; ++variant) {
      SCOPED_TRACE("n " + std::to_string(n) + " variant " + std::to_string(variant));
      std::mt19937 rng(100 * n + variant);
      const Eigen::MatrixXd A = randomOffDiagonal(n, 0.1, rng) + Eigen::MatrixXd::Identity(n, n);
      std::vector<int> empty;
      if (n >= 5) empty = {0, n / 2, n - 1};
      Input in = toInput(zeroRows(fromDense(A), empty, false), static_cast<Layout>(variant),
                         variant % 2, 7 + variant);
      addOutOfRange(in, rng);
      const std::vector<int> order = amdOrder(in.pattern());
      EXPECT_TRUE(isPermutation(order, n));
      EXPECT_EQ(order, amdOrder(in.pattern()));
    }
  }
}

SymMatrix star(int n, int hub) {
  SymMatrix S;
  S.n = n;
  for (int i = 0; i < n; ++i) {
    S.add(i, i, 1.0);
    if (i != hub) S.add(i, hub, 1.0);
  }
  return S;
}

// An arrow matrix is a star graph: eliminating a leaf fills nothing, eliminating the hub early
// fills everything. Minimum degree takes the leaves first; at the very end the hub and the last
// leaf both have degree 1, so the hub is last or second to last, and nothing fills.
TEST(LdlOrder, TakesTheLeavesOfAStarBeforeItsHub) {
  for (int n : {3, 10, 50}) {
    for (int hub : {0, n / 2, n - 1}) {
      SCOPED_TRACE("n " + std::to_string(n) + " hub " + std::to_string(hub));
      const Input in = toInput(star(n, hub));
      const std::vector<int> order = amdOrder(in.pattern());
      ASSERT_TRUE(isPermutation(order, n));
      const auto at = std::find(order.begin(), order.end(), hub) - order.begin();
      EXPECT_GE(at, n - 2);
      EXPECT_EQ(eliminate(graphOf(in), order).fill, 0);
    }
  }
}

SymMatrix tree(const std::vector<int>& parent, const std::vector<int>& label) {
  SymMatrix S;
  S.n = static_cast<int>(parent.size());
  for (int i = 0; i < S.n; ++i) {
    S.add(label[i], label[i], 1.0);
    if (parent[i] >= 0) S.add(label[i], label[parent[i]], 1.0);
  }
  return S;
}

// On a path, or any tree, a leaf always has the least degree and eliminating it fills nothing:
// a minimum-degree order has no fill at all (replayed by the symbolic elimination above). Paths
// and random trees with random labels, so index order cannot help.
TEST(LdlOrder, CreatesNoFillOnPathsAndTrees) {
  std::mt19937 rng(11);
  for (int n : {2, 3, 10, 50, 300}) {
    std::vector<int> path(n), random(n);
    for (int i = 0; i < n; ++i) {
      path[i] = i - 1;
      random[i] = i == 0 ? -1 : std::uniform_int_distribution<int>(0, i - 1)(rng);
    }
    for (const auto& [what, parent, label] :
         {std::make_tuple("path", path, naturalOrder(n)),
          std::make_tuple("shuffled path", path, randomPermutation(n, rng)),
          std::make_tuple("random tree", random, randomPermutation(n, rng))}) {
      SCOPED_TRACE(std::string(what) + " n " + std::to_string(n));
      const Input in = toInput(tree(parent, label), Layout::Mixed, 0, 3);
      const std::vector<int> order = amdOrder(in.pattern());
      ASSERT_TRUE(isPermutation(order, n));
      EXPECT_EQ(eliminate(graphOf(in), order).fill, 0);
    }
  }
}

// AMD sees the pattern only through the columns amdOrder builds from the triplets: one matrix
// in any layout (either triangle, split duplicates, base 0 or 1, out-of-range triplets) must get
// one order.
TEST(LdlOrder, GivesOneOrderToOneMatrixWhateverItsTriplets) {
  for (int n : {5, 40, 200}) {
    std::mt19937 rng(300 + n);
    const SymMatrix S = fromDense(randomOffDiagonal(n, 0.08, rng));
    const std::vector<int> reference = amdOrder(toInput(S, Layout::Lower, 0).pattern());
    ASSERT_TRUE(isPermutation(reference, n));
    for (int variant = 0; variant < 4; ++variant) {
      SCOPED_TRACE("n " + std::to_string(n) + " layout " + kLayoutNames[variant]);
      Input in = toInput(S, static_cast<Layout>(variant), variant % 2, 21 + variant);
      addOutOfRange(in, rng);
      EXPECT_EQ(amdOrder(in.pattern()), reference);
    }
  }
}

// The order is there to cut fill: on KKT systems like Ipopt's (slacks, multipliers, banded
// variables) and on random patterns it must fill far less than eliminating in index order.
TEST(LdlOrder, FillsLessThanTheIndexOrder) {
  std::mt19937 rng(12);
  std::vector<std::pair<std::string, Input>> patterns;
  patterns.emplace_back("random n 200", toInput(fromDense(randomOffDiagonal(200, 0.03, rng))));
  patterns.emplace_back("kkt", kktCase({20, 60, 4, 0.0, Hessian::Banded, Regime::Moderate, 13}).in);
  patterns.emplace_back("kkt dense W",
                        kktCase({30, 90, 6, 0.0, Hessian::Indefinite, Regime::Moderate, 15}).in);
  for (const auto& [name, in] : patterns) {
    SCOPED_TRACE(name);
    const std::vector<int> order = amdOrder(in.pattern());
    ASSERT_TRUE(isPermutation(order, in.n));
    const Graph g = graphOf(in);
    const int fill = eliminate(g, order).fill;
    const int natural = eliminate(g, naturalOrder(in.n)).fill;
    EXPECT_LT(fill, natural / 2) << "fill " << fill << " against " << natural << " in index order";
    ::testing::Test::RecordProperty(name + " fill", std::to_string(fill));
  }
}

// In a KKT system a slack couples only to its own multiplier (degree 1); here every other node
// has degree ≥ 2, so the slacks are the leaves that amdOrder takes first (the header's claim).
// How the multipliers and variables follow is AMD's choice; recorded.
TEST(LdlOrder, TakesTheSlacksOfAKktSystemFirst) {
  const KktSpec spec{20, 60, 4, 0.0, Hessian::Banded, Regime::Moderate, 14};
  const Kkt k = randomKkt(spec);
  const Input in = toInput(assemble(k), Layout::Lower, 1);
  const Graph g = graphOf(in);
  for (int v = 0; v < in.n; ++v) {
    const int degree = static_cast<int>(std::count(g.adj[v].begin(), g.adj[v].end(), 1));
    if (v < k.s(0) || v > k.s(k.md - 1)) {
      ASSERT_GE(degree, 2) << "test construction, node " << v;
    }
  }
  const std::vector<int> order = amdOrder(in.pattern());
  ASSERT_TRUE(isPermutation(order, in.n));
  for (int p = 0; p < k.md; ++p)
    EXPECT_TRUE(order[p] >= k.s(0) && order[p] <= k.s(k.md - 1))
        << "position " << p << " holds node " << order[p] << ", not a slack";
  int lastMultiplier = 0, firstVariable = in.n;
  for (int p = 0; p < in.n; ++p) {
    if (order[p] >= k.yc(0)) lastMultiplier = p;
    if (order[p] < k.nx) firstVariable = std::min(firstVariable, p);
  }
  ::testing::Test::RecordProperty("last multiplier at", std::to_string(lastMultiplier));
  ::testing::Test::RecordProperty("first variable at", std::to_string(firstVariable));
  ::testing::Test::RecordProperty("fill", std::to_string(eliminate(g, order).fill));
  ::testing::Test::RecordProperty("fill natural order",
                                  std::to_string(eliminate(g, naturalOrder(in.n)).fill));
}

}  // namespace
}  // namespace pemo::solvers::ldl::test
