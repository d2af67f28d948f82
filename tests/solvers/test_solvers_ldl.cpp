// The sparse symmetric-indefinite LDLᵀ that solves Ipopt's KKT systems (solvers/src/ldl).
//
// Every expected value comes from an independent reference: the dense matrix the triplets
// describe (by the header's rules) and Eigen for residuals, Eigen::SelfAdjointEigenSolver for the
// number of negative eigenvalues (or, where the matrix is too ill-conditioned for that, a block
// elimination whose inertia follows from Sylvester's law), and a symbolic elimination written
// here for the orderings. Every array handed to the library has a guard zone of sentinels after
// its end, checked after every call.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "ldl/kkt_ldl.hpp"
#include "ldl/symbolic.hpp"

namespace pemo::solvers::ldl {
namespace {

// Pivot tolerances: Ipopt's default for its MA27/MA57 interfaces, and MA27's own default.
constexpr double kIpoptTolerance = 1e-8;
constexpr double kTolerance = 0.1;
// The normwise backward error of a stable LDLᵀ is O(n ε ρ) with a small growth ρ; 1e-12 is about
// 4500 ε (n ≤ 1060 here).
constexpr double kBackward = 1e-12;
// Eigen's eigenvalues are accurate to about n ε max|λ| (≤ 2.4e-13 max|λ| here): an eigenvalue
// count is trusted when min|λ| / max|λ| exceeds this, a margin of 400.
constexpr double kReliable = 1e-10;
constexpr int kDelayed = 4;    // the `delayed` the helpers pass to factorSizes()
constexpr int kMaxCalls = 64;  // factor() calls before the retry loop gives up
constexpr int kGuard = 16;     // sentinel elements after every array handed to the library

// ---------------------------------------------------------------------------------------------
// Random numbers

double normal(std::mt19937& rng) {
  return std::normal_distribution<double>(0.0, 1.0)(rng);
}

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

double logUniform(std::mt19937& rng, double lo, double hi) {
  return std::exp(uniform(rng, std::log(lo), std::log(hi)));
}

bool chance(std::mt19937& rng, double p) {
  return std::bernoulli_distribution(p)(rng);
}

std::vector<int> randomPermutation(int n, std::mt19937& rng) {
  std::vector<int> p(n);
  std::iota(p.begin(), p.end(), 0);
  std::shuffle(p.begin(), p.end(), rng);
  return p;
}

std::vector<int> naturalOrder(int n) {
  std::vector<int> p(n);
  std::iota(p.begin(), p.end(), 0);
  return p;
}

bool isPermutation(const std::vector<int>& p, int n) {
  if (static_cast<int>(p.size()) != n) return false;
  std::vector<char> seen(n, 0);
  for (int v : p) {
    if (v < 0 || v >= n || seen[v]) return false;
    seen[v] = 1;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// Matrices and their triplets

/// A symmetric matrix as lower-triangle entries (row >= col). Duplicates sum and explicit zeros
/// stay in the pattern, as in Ipopt's KKT triplets (its δ diagonal is there even when δ = 0).
struct SymMatrix {
  struct Entry {
    int row, col;
    double value;
  };
  int n = 0;
  std::vector<Entry> entries;
  void add(int i, int j, double v) { entries.push_back({std::max(i, j), std::min(i, j), v}); }
};

/// The nonzero lower entries of A, and its whole diagonal when `diagonal` is set.
SymMatrix fromDense(const Eigen::MatrixXd& A, bool diagonal = true) {
  SymMatrix S;
  S.n = static_cast<int>(A.rows());
  for (int j = 0; j < S.n; ++j)
    for (int i = j; i < S.n; ++i)
      if (A(i, j) != 0.0 || (i == j && diagonal)) S.add(i, j, A(i, j));
  return S;
}

/// S with every entry in the rows and columns `indices` removed (keepPattern false: the indices
/// appear in no triplet) or set to zero (keepPattern true: explicit zeros).
SymMatrix zeroRows(SymMatrix S, const std::vector<int>& indices, bool keepPattern) {
  auto hit = [&](const SymMatrix::Entry& e) {
    return std::count(indices.begin(), indices.end(), e.row) +
               std::count(indices.begin(), indices.end(), e.col) >
           0;
  };
  if (keepPattern) {
    for (auto& e : S.entries)
      if (hit(e)) e.value = 0.0;
  } else {
    S.entries.erase(std::remove_if(S.entries.begin(), S.entries.end(), hit), S.entries.end());
  }
  return S;
}

/// The triplets factor() sees, counted from `base`.
struct Input {
  int n = 0;
  int base = 0;
  std::vector<int> rows, cols;
  std::vector<double> values;
  Triplets pattern() const {
    return {n, static_cast<int>(rows.size()), rows.data(), cols.data(), base};
  }
  void push(int i, int j, double v) {
    rows.push_back(i + base);
    cols.push_back(j + base);
    values.push_back(v);
  }
};

void shuffle(Input& in, std::mt19937& rng) {
  const std::vector<int> p = randomPermutation(static_cast<int>(in.rows.size()), rng);
  Input out = in;
  for (size_t k = 0; k < p.size(); ++k) {
    out.rows[k] = in.rows[p[k]];
    out.cols[k] = in.cols[p[k]];
    out.values[k] = in.values[p[k]];
  }
  in = out;
}

enum class Layout { Lower, Upper, Mixed, Split };
const char* const kLayoutNames[] = {"lower", "upper", "mixed", "split"};

/// A as triplets: every entry in the lower triangle, the upper, a random one (Mixed), or (Split)
/// about half of them as two parts that sum to the entry, each part in a random triangle. Mixed
/// and Split also shuffle the triplets.
Input toInput(const SymMatrix& A, Layout layout = Layout::Lower, int base = 0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  Input in;
  in.n = A.n;
  in.base = base;
  auto place = [&](int i, int j, double v, bool lower) {
    lower ? in.push(i, j, v) : in.push(j, i, v);
  };
  for (const auto& e : A.entries) {
    const bool lower = layout == Layout::Lower || (layout != Layout::Upper && chance(rng, 0.5));
    if (layout != Layout::Split || !chance(rng, 0.5)) {
      place(e.row, e.col, e.value, lower);
      continue;
    }
    const double part = e.value * uniform(rng, 0.25, 0.75);
    place(e.row, e.col, part, lower);
    place(e.row, e.col, e.value - part, chance(rng, 0.5));
  }
  if (layout == Layout::Mixed || layout == Layout::Split) shuffle(in, rng);
  return in;
}

/// Appends triplets outside 0..n-1 (after the base shift) with huge values; the header says
/// they are ignored.
void addOutOfRange(Input& in, std::mt19937& rng) {
  const int n = in.n;
  const int bad[][2] = {{n, 0}, {0, n}, {-1, 0}, {n + 7, n + 7}, {-5, -5}, {n - 1, n}};
  for (const auto& rc : bad) in.push(rc[0], rc[1], 1e30);
  shuffle(in, rng);
}

/// The matrix the triplets describe by the header's rules: (i, j) and (j, i) name the same
/// entry, duplicates sum, out-of-range triplets are ignored.
Eigen::MatrixXd denseOf(const Input& in) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(in.n, in.n);
  for (size_t k = 0; k < in.rows.size(); ++k) {
    const int i = in.rows[k] - in.base, j = in.cols[k] - in.base;
    if (i < 0 || j < 0 || i >= in.n || j >= in.n) continue;
    A(i, j) += in.values[k];
    if (i != j) A(j, i) += in.values[k];
  }
  return A;
}

// ---------------------------------------------------------------------------------------------
// References: inertia and backward error

struct Spectrum {
  int negative = 0;
  double separation = 1.0;  // min|λ| / max|λ|: how far the count is from changing
};

Spectrum spectrumOf(const Eigen::MatrixXd& A) {
  if (A.rows() == 0) return {};
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A, Eigen::EigenvaluesOnly);
  const Eigen::VectorXd l = eig.eigenvalues();
  const double largest = l.cwiseAbs().maxCoeff();
  return {static_cast<int>((l.array() < 0.0).count()),
          largest > 0.0 ? l.cwiseAbs().minCoeff() / largest : 0.0};
}

/// ||A x − b|| / (||A|| ||x|| + ||b||) in the ∞-norm; infinite when x is not finite.
double backwardError(const Eigen::MatrixXd& A, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
  if (!x.allFinite()) return std::numeric_limits<double>::infinity();
  const double normA = A.cwiseAbs().rowwise().sum().maxCoeff();
  const double scale = normA * x.lpNorm<Eigen::Infinity>() + b.lpNorm<Eigen::Infinity>();
  const double r = (A * x - b).lpNorm<Eigen::Infinity>();
  return scale > 0.0 ? r / scale : r;
}

// ---------------------------------------------------------------------------------------------
// Symbolic elimination, to judge orderings independently of factor()

struct Graph {
  int n = 0;
  std::vector<std::vector<char>> adj;
};

Graph graphOf(const Input& in) {
  Graph g;
  g.n = in.n;
  g.adj.assign(in.n, std::vector<char>(in.n, 0));
  for (size_t k = 0; k < in.rows.size(); ++k) {
    const int i = in.rows[k] - in.base, j = in.cols[k] - in.base;
    if (i < 0 || j < 0 || i >= in.n || j >= in.n || i == j) continue;
    g.adj[i][j] = g.adj[j][i] = 1;
  }
  return g;
}

struct Elimination {
  long fill = 0;            // edges the elimination adds
  std::vector<int> parent;  // elimination tree (-1 at a root)
  int worstExcess = 0;      // max over steps of (degree of the node taken − least degree left)
};

Elimination eliminate(Graph g, const std::vector<int>& order) {
  const int n = g.n;
  std::vector<int> position(n), degree(n);
  for (int k = 0; k < n; ++k) position[order[k]] = k;
  for (int v = 0; v < n; ++v)
    degree[v] = static_cast<int>(std::count(g.adj[v].begin(), g.adj[v].end(), 1));
  std::vector<char> alive(n, 1);
  Elimination e;
  e.parent.assign(n, -1);
  for (int k = 0; k < n; ++k) {
    const int v = order[k];
    int least = n;
    for (int u = 0; u < n; ++u)
      if (alive[u]) least = std::min(least, degree[u]);
    e.worstExcess = std::max(e.worstExcess, degree[v] - least);
    std::vector<int> nb;
    for (int u = 0; u < n; ++u)
      if (alive[u] && g.adj[v][u]) nb.push_back(u);
    for (size_t a = 0; a < nb.size(); ++a)
      for (size_t b = a + 1; b < nb.size(); ++b)
        if (!g.adj[nb[a]][nb[b]]) {
          g.adj[nb[a]][nb[b]] = g.adj[nb[b]][nb[a]] = 1;
          ++degree[nb[a]], ++degree[nb[b]], ++e.fill;
        }
    for (int u : nb) {
      g.adj[u][v] = g.adj[v][u] = 0;
      --degree[u];
      if (e.parent[v] < 0 || position[u] < position[e.parent[v]]) e.parent[v] = u;
    }
    alive[v] = 0;
  }
  return e;
}

int ancestorCount(const std::vector<int>& parent, int v) {
  int count = 0;
  for (int p = parent[v]; p >= 0; p = parent[p]) ++count;
  return count;
}

// ---------------------------------------------------------------------------------------------
// Calling the library: guarded arrays, the retry protocol, solves

double sentinel(double) {
  const std::uint64_t bits = 0x7FFDEAD5EED12345ULL;  // a quiet NaN with a payload
  double d;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}
int sentinel(int) {
  return -0x5EED1234;
}

/// An array with kGuard sentinel elements after its `count`, compared bitwise afterwards. The
/// double sentinel is a NaN, so reading it spoils the results as well.
template <class T>
class Guarded {
 public:
  Guarded() { reset(0, T{}); }
  Guarded(long count, T fill) { reset(count, fill); }
  void reset(long count, T fill) {
    count_ = count;
    data_.assign(static_cast<size_t>(count + kGuard), fill);
    std::fill(data_.begin() + count, data_.end(), sentinel(T{}));
  }
  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }
  long count() const { return count_; }
  bool intact() const {
    const T s = sentinel(T{});
    for (size_t k = static_cast<size_t>(count_); k < data_.size(); ++k)
      if (std::memcmp(&data_[k], &s, sizeof(T)) != 0) return false;
    return true;
  }
  const std::vector<T>& all() const { return data_; }

 private:
  std::vector<T> data_;
  long count_ = 0;
};

struct Factorization {
  std::vector<int> order;
  Sizes sizes;
  Guarded<double> doubles;
  Guarded<int> ints;
  FactorInfo info;
  int calls = 0;  // factor() calls so far
};

std::string describe(const FactorInfo& info) {
  static const char* const names[] = {"Ok", "Singular", "NeedMoreDoubles", "NeedMoreInts"};
  const int s = static_cast<int>(info.status);
  std::ostringstream out;
  out << "status " << (s >= 0 && s < 4 ? names[s] : "?") << ", negative " << info.negative
      << ", rank " << info.rank << ", twoByTwo " << info.twoByTwo << ", dense " << info.dense
      << ", required " << info.required;
  return out.str();
}

/// The order (minimum degree unless given), factorSizes(delayed) and arrays of that size.
Factorization prepare(const Input& in, int delayed, std::vector<int> order = {}) {
  Factorization f;
  f.order = order.empty() ? minimumDegreeOrder(in.pattern()) : std::move(order);
  if (!isPermutation(f.order, in.n)) {
    ADD_FAILURE() << "the order is not a permutation of 0.." << in.n - 1 << "; using 0..n-1";
    f.order = naturalOrder(in.n);
  }
  f.sizes = factorSizes(in.pattern(), f.order.data(), delayed);
  EXPECT_GE(f.sizes.doubles, 0);
  EXPECT_GE(f.sizes.ints, 0);
  f.doubles.reset(std::max(0L, f.sizes.doubles), 0.0);
  f.ints.reset(std::max(0L, f.sizes.ints), 0);
  return f;
}

/// One factor() call, checking the guard zones and what FactorInfo promises.
FactorInfo factorOnce(Factorization& f, const Input& in, double tolerance) {
  const FactorInfo info =
      factor(in.pattern(), in.values.data(), f.order.data(), tolerance, f.doubles.data(),
             f.doubles.count(), f.ints.data(), f.ints.count());
  ++f.calls;
  EXPECT_TRUE(f.doubles.intact()) << "factor() wrote past doubles[" << f.doubles.count() << "]";
  EXPECT_TRUE(f.ints.intact()) << "factor() wrote past ints[" << f.ints.count() << "]";
  const int n = in.n;
  if (info.status == FactorStatus::Ok || info.status == FactorStatus::Singular) {
    EXPECT_GE(info.negative, 0) << describe(info);
    EXPECT_LE(info.negative, info.rank) << describe(info);
    EXPECT_GE(info.twoByTwo, 0) << describe(info);
    EXPECT_LE(2 * info.twoByTwo, n) << describe(info);
    EXPECT_GE(info.dense, 0) << describe(info);
    EXPECT_LE(info.dense, n) << describe(info);
    if (info.status == FactorStatus::Ok) {
      EXPECT_EQ(info.rank, n) << describe(info);
    }
    if (info.status == FactorStatus::Singular) {
      EXPECT_GE(info.rank, 0) << describe(info);
      EXPECT_LT(info.rank, n) << describe(info);
    }
  }
  if (info.status == FactorStatus::NeedMoreDoubles || info.status == FactorStatus::NeedMoreInts) {
    EXPECT_GT(info.dense, 0) << "the order asked for: " << describe(info);
    EXPECT_LE(info.dense, n) << "the order asked for: " << describe(info);
  }
  return info;
}

/// The retry protocol: on NeedMoreDoubles / NeedMoreInts grow that array to `required` (which
/// must exceed what it had) and factor again.
void factorWithRetry(Factorization& f, const Input& in, double tolerance) {
  for (int call = 0; call < kMaxCalls; ++call) {
    f.info = factorOnce(f, in, tolerance);
    const bool doubles = f.info.status == FactorStatus::NeedMoreDoubles;
    if (!doubles && f.info.status != FactorStatus::NeedMoreInts) return;
    const long had = doubles ? f.doubles.count() : f.ints.count();
    EXPECT_GT(f.info.required, had) << "asked for no more than it had: " << describe(f.info);
    if (f.info.required > 400'000'000L) {
      ADD_FAILURE() << "implausible storage request: " << describe(f.info);
      return;
    }
    const long grow = std::max(f.info.required, had + 1);
    doubles ? f.doubles.reset(grow, 0.0) : f.ints.reset(grow, 0);
  }
  ADD_FAILURE() << "factor() still asks for storage after " << kMaxCalls
                << " calls: " << describe(f.info);
}

/// order → factorSizes(delayed) → allocate → factor, retrying as the protocol says.
Factorization factorize(const Input& in, double tolerance, int delayed = kDelayed,
                        std::vector<int> order = {}) {
  Factorization f = prepare(in, delayed, std::move(order));
  factorWithRetry(f, in, tolerance);
  return f;
}

/// x = A⁻¹ b by solve(), with guard zones after rhs and work and work filled with NaN (it is
/// scratch: reading it before writing it shows in x).
Eigen::VectorXd solveWith(const Factorization& f, const Eigen::VectorXd& b) {
  const long n = b.size();
  Guarded<double> rhs(n, 0.0), work(n, std::numeric_limits<double>::quiet_NaN());
  std::copy(b.data(), b.data() + n, rhs.data());
  solve(f.doubles.data(), f.ints.data(), rhs.data(), work.data());
  EXPECT_TRUE(rhs.intact()) << "solve() wrote past rhs[n - 1]";
  EXPECT_TRUE(work.intact()) << "solve() wrote past work[n - 1]";
  return Eigen::Map<const Eigen::VectorXd>(rhs.data(), n);
}

/// Solves several right-hand sides (random, A x for a random x, a unit vector, entries graded
/// over 12 decades) to the backward-error bound, after `refinementSteps` steps of iterative
/// refinement, and A⁻¹ 0 = 0 exactly. Returns the worst error.
double expectSolves(const Eigen::MatrixXd& A, const Factorization& f, unsigned seed,
                    double bound = kBackward, int refinementSteps = 0) {
  const int n = static_cast<int>(A.rows());
  std::mt19937 rng(seed);
  Eigen::VectorXd b(n), x(n), graded(n);
  for (int i = 0; i < n; ++i) {
    b[i] = normal(rng);
    x[i] = normal(rng);
    graded[i] = normal(rng) * std::pow(10.0, uniform(rng, -6.0, 6.0));
  }
  const std::pair<const char*, Eigen::VectorXd> cases[] = {
      {"random", b}, {"A x", A * x}, {"unit", Eigen::VectorXd::Unit(n, n / 2)}, {"graded", graded}};
  double worst = 0.0;
  for (const auto& [name, rhs] : cases) {
    Eigen::VectorXd solution = solveWith(f, rhs);
    for (int step = 0; step < refinementSteps; ++step) solution += solveWith(f, rhs - A * solution);
    const double error = backwardError(A, solution, rhs);
    EXPECT_LE(error, bound) << name << " right-hand side, n = " << n;
    worst = std::max(worst, error);
  }
  const Eigen::VectorXd zero = solveWith(f, Eigen::VectorXd::Zero(n));
  EXPECT_TRUE((zero.array() == 0.0).all()) << "A⁻¹ 0 must be exactly 0";
  return worst;
}

/// A matrix to factor with the number of negative eigenvalues it has.
struct Case {
  std::string name;
  Input in;
  int negative = 0;
  double tolerance = kTolerance;
};

/// factorize() and what every nonsingular case shares: status Ok, rank n, the expected number of
/// negative eigenvalues, the backward error of several solves.
Factorization expectFactorsAndSolves(const Case& c, int delayed = kDelayed,
                                     std::vector<int> order = {}) {
  SCOPED_TRACE(c.name);
  Factorization f = factorize(c.in, c.tolerance, delayed, std::move(order));
  EXPECT_EQ(f.info.status, FactorStatus::Ok) << describe(f.info);
  if (f.info.status != FactorStatus::Ok) return f;
  EXPECT_EQ(f.info.negative, c.negative) << describe(f.info);
  // Threshold pivoting at Ipopt's 1e-8 takes pivots down to 1e-8 of their column, as MA27 does
  // (an equality multiplier's -δ = -1e-8 against entries near 1 gave backward errors of 2e-10).
  // Ipopt refines every solve (min_refinement_steps 1), so that solve is the one judged there.
  const int refinement = c.tolerance <= kIpoptTolerance ? 1 : 0;
  expectSolves(denseOf(c.in), f, static_cast<unsigned>(c.in.n) + 17u, kBackward, refinement);
  return f;
}

void recordPivots(const std::string& key, const Factorization& f) {
  ::testing::Test::RecordProperty(
      key, "twoByTwo " + std::to_string(f.info.twoByTwo) + " dense " +
               std::to_string(f.info.dense) + " calls " + std::to_string(f.calls) + " doubles " +
               std::to_string(f.doubles.count()) + " ints " + std::to_string(f.ints.count()));
}

// ---------------------------------------------------------------------------------------------
// Test matrices

/// Symmetric, zero diagonal, N(0,1) off-diagonal entries at `density`.
Eigen::MatrixXd randomOffDiagonal(int n, double density, std::mt19937& rng) {
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = j + 1; i < n; ++i)
      if (chance(rng, density)) R(i, j) = R(j, i) = normal(rng);
  return R;
}

Eigen::VectorXd rowAbsSums(const Eigen::MatrixXd& A) {
  return A.cwiseAbs().rowwise().sum();
}

/// Positive definite with ~10 % density: strictly diagonally dominant, or R shifted just past its
/// least eigenvalue (definite, far from dominant: small pivots next to large entries).
Case spdCase(int n, bool dominant, Layout layout, int base, unsigned seed) {
  std::mt19937 rng(seed);
  Eigen::MatrixXd A = randomOffDiagonal(n, 0.1, rng);
  if (dominant) {
    const Eigen::VectorXd sums = rowAbsSums(A);
    for (int i = 0; i < n; ++i) A(i, i) = sums[i] + logUniform(rng, 0.1, 10.0);
  } else {
    const double least = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues()[0];
    A.diagonal().array() += -least + logUniform(rng, 0.01, 1.0);
  }
  Case c{"spd n " + std::to_string(n) + (dominant ? " dominant " : " shifted ") +
             kLayoutNames[static_cast<int>(layout)] + " base " + std::to_string(base),
         toInput(fromDense(A), layout, base, seed), 0, kTolerance};
  return c;
}

/// Random signs on the diagonal, |a_ii| = weight × (off-diagonal row sum) + U(0.5, 1.5). With
/// weight ≥ 1 it is strictly dominant and has as many negative eigenvalues as negative diagonal
/// entries; below 1 Eigen gives the count (and must be reliable).
Case indefiniteCase(int n, double weight, double density, Layout layout, int base, unsigned seed) {
  std::mt19937 rng(seed);
  Eigen::MatrixXd A = randomOffDiagonal(n, density, rng);
  const Eigen::VectorXd sums = rowAbsSums(A);
  int negativeDiagonal = 0;
  for (int i = 0; i < n; ++i) {
    const bool negative = chance(rng, 0.5);
    negativeDiagonal += negative;
    A(i, i) = (negative ? -1.0 : 1.0) * (weight * sums[i] + uniform(rng, 0.5, 1.5));
  }
  const Spectrum s = spectrumOf(A);
  EXPECT_GT(s.separation, kReliable) << "reference inertia unreliable: pick another seed";
  if (weight >= 1.0) {
    EXPECT_EQ(s.negative, negativeDiagonal) << "test construction";
  }
  std::ostringstream name;
  name << "indefinite n " << n << " weight " << weight << " density " << density << " "
       << kLayoutNames[static_cast<int>(layout)] << " base " << base << " seed " << seed;
  return {name.str(), toInput(fromDense(A), layout, base, seed), s.negative, kTolerance};
}

/// [0 Bᵀ; B 0] with B square (h x h), sparse and nonsingular: eigenvalues ±σ(B), so h negative.
/// The zero diagonal is in the pattern or not.
Case saddleCase(int h, bool diagonalInPattern, unsigned seed) {
  std::mt19937 rng(seed);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(h, h);
  for (int i = 0; i < h; ++i) {
    B(i, i) = (chance(rng, 0.5) ? -1.0 : 1.0) * uniform(rng, 0.5, 1.5);
    for (int j = 0; j < h; ++j)
      if (j != i && chance(rng, std::max(0.1, 2.0 / h))) B(i, j) = normal(rng);
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(B);
  const Eigen::VectorXd sv = svd.singularValues();
  EXPECT_GT(sv[h - 1] / sv[0], 1e-8) << "test construction: B must be nonsingular";
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * h, 2 * h);
  A.bottomLeftCorner(h, h) = B;
  A.topRightCorner(h, h) = B.transpose();
  const Spectrum s = spectrumOf(A);
  EXPECT_EQ(s.negative, h) << "test construction";
  return {
      "saddle h " + std::to_string(h) + (diagonalInPattern ? " with" : " without") + " diagonal",
      toInput(fromDense(A, diagonalInPattern), Layout::Mixed, 0, seed), h, kTolerance};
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

// ---------------------------------------------------------------------------------------------
// Ipopt's augmented system

enum class Hessian { Diagonal, Banded, Indefinite };
enum class Regime { Moderate, NearConvergence };

struct KktSpec {
  int nx = 20, md = 60, mc = 0;
  double delta = 0.0;
  Hessian hessian = Hessian::Banded;
  Regime regime = Regime::Moderate;
  unsigned seed = 1;
};

/// Ipopt's augmented system before assembly, unknowns ordered x, s, y_c, y_d:
///   [W+Σx  0    Jcᵀ   Jdᵀ ]
///   [0     Σs   0     −I  ]
///   [Jc    0    −δI   0   ]
///   [Jd    −I   0     −δI ]
/// Each row of J touches `width` consecutive x (B-spline supports). Σx is a diagonal entry of its
/// own next to W's (Ipopt passes them as duplicates) and the −δ diagonal is in the pattern at δ =
/// 0.
struct Kkt {
  int nx = 0, md = 0, mc = 0, bandwidth = 0, width = 0;
  Eigen::MatrixXd W, Jc, Jd;  // dense holders: the pattern is W's band and each row's window
  std::vector<int> startC, startD;
  Eigen::VectorXd sigmaX, sigmaS;
  double delta = 0.0;
  bool definite = true;  // W + Σx positive definite by construction
  int n() const { return nx + 2 * md + mc; }
  int s(int i) const { return nx + i; }
  int yc(int i) const { return nx + md + i; }
  int yd(int i) const { return nx + md + mc + i; }
};

Eigen::MatrixXd hessianOf(int nx, int bandwidth, Hessian kind, std::mt19937& rng) {
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(nx, nx);
  for (int j = 0; j < nx; ++j)
    for (int i = j + 1; i <= std::min(nx - 1, j + bandwidth); ++i) W(i, j) = W(j, i) = normal(rng);
  const Eigen::VectorXd sums = rowAbsSums(W);
  for (int j = 0; j < nx; ++j) {
    if (kind == Hessian::Diagonal) W(j, j) = logUniform(rng, 0.1, 10.0);
    if (kind == Hessian::Banded) W(j, j) = sums[j] + uniform(rng, 0.1, 1.0);
    if (kind == Hessian::Indefinite) W(j, j) = normal(rng);
  }
  if (kind == Hessian::Indefinite) {  // shift between the k-th and (k+1)-th eigenvalue
    const int k = 1 + nx / 10;
    const Eigen::VectorXd l = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(W).eigenvalues();
    W.diagonal().array() -= 0.5 * (l[k - 1] + l[k]);
  }
  return W;
}

Kkt randomKkt(const KktSpec& spec) {
  std::mt19937 rng(spec.seed);
  Kkt k;
  k.nx = spec.nx, k.md = spec.md, k.mc = spec.mc, k.delta = spec.delta;
  k.bandwidth = spec.hessian == Hessian::Diagonal ? 0 : 3;
  k.width = std::min(10, spec.nx);
  k.definite = spec.hessian != Hessian::Indefinite;
  k.W = hessianOf(k.nx, k.bandwidth, spec.hessian, rng);
  auto rowsOf = [&](int m, Eigen::MatrixXd& J, std::vector<int>& start) {
    J = Eigen::MatrixXd::Zero(m, k.nx);
    start.resize(m);
    for (int i = 0; i < m; ++i) {
      start[i] = std::uniform_int_distribution<int>(0, k.nx - k.width)(rng);
      for (int t = 0; t < k.width; ++t) J(i, start[i] + t) = normal(rng);
    }
  };
  rowsOf(k.mc, k.Jc, k.startC);
  rowsOf(k.md, k.Jd, k.startD);
  k.sigmaX.resize(k.nx);
  k.sigmaS.resize(k.md);
  if (spec.regime == Regime::Moderate) {
    for (int j = 0; j < k.nx; ++j) k.sigmaX[j] = logUniform(rng, 1e-3, 1.0);
    for (int i = 0; i < k.md; ++i) k.sigmaS[i] = logUniform(rng, 1e-2, 1e2);
    return k;
  }
  // Near convergence: most bounds inactive (Σ tiny), a few active (Σ huge). Huge Σx only where W
  // is definite, where the inertia is known without an eigensolver.
  for (int j = 0; j < k.nx; ++j)
    k.sigmaX[j] =
        k.definite && chance(rng, 0.1) ? logUniform(rng, 1e8, 1e10) : logUniform(rng, 1e-9, 1e-6);
  const int active = k.md == 0 ? 0 : std::clamp(k.md / 20, 1, std::max(1, (k.nx - k.mc) / 4));
  const std::vector<int> rows = randomPermutation(k.md, rng);
  for (int i = 0; i < k.md; ++i) k.sigmaS[i] = logUniform(rng, 1e-9, 1e-6);
  for (int t = 0; t < active; ++t) k.sigmaS[rows[t]] = logUniform(rng, 1e8, 1e10);
  return k;
}

SymMatrix assemble(const Kkt& k) {
  SymMatrix S;
  S.n = k.n();
  for (int j = 0; j < k.nx; ++j)
    for (int i = j; i <= std::min(k.nx - 1, j + k.bandwidth); ++i) S.add(i, j, k.W(i, j));
  for (int j = 0; j < k.nx; ++j) S.add(j, j, k.sigmaX[j]);
  for (int i = 0; i < k.md; ++i) {
    S.add(k.s(i), k.s(i), k.sigmaS[i]);
    S.add(k.yd(i), k.s(i), -1.0);
  }
  for (int i = 0; i < k.mc; ++i) {
    for (int t = 0; t < k.width; ++t) S.add(k.yc(i), k.startC[i] + t, k.Jc(i, k.startC[i] + t));
    S.add(k.yc(i), k.yc(i), -k.delta);
  }
  for (int i = 0; i < k.md; ++i) {
    for (int t = 0; t < k.width; ++t) S.add(k.yd(i), k.startD[i] + t, k.Jd(i, k.startD[i] + t));
    S.add(k.yd(i), k.yd(i), -k.delta);
  }
  return S;
}

/// The inertia of the KKT matrix by block elimination (Sylvester's law at each step): each slack
/// pivot Σs > 0 is positive and leaves −D = −(δ + 1/Σs) on its multiplier; the multipliers of rows
/// with Σs ≤ 1 (D ≥ 1) are negative pivots adding Jdᵢᵀ Jdᵢ / D to W + Σx. What is left,
///   R = [M Jaᵀ Jcᵀ; Ja −Da 0; Jc 0 −δI],
/// is of moderate size and conditioning, and Eigen counts its negative eigenvalues.
Spectrum reducedInertia(const Kkt& k) {
  Eigen::MatrixXd M = k.W;
  M.diagonal() += k.sigmaX;
  std::vector<int> rest;
  int inactive = 0;
  for (int i = 0; i < k.md; ++i) {
    const double D = k.delta + 1.0 / k.sigmaS[i];
    if (k.sigmaS[i] <= 1.0) {
      M += k.Jd.row(i).transpose() * k.Jd.row(i) / D;
      ++inactive;
    } else {
      rest.push_back(i);
    }
  }
  const int a = static_cast<int>(rest.size()), r = k.nx + a + k.mc;
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(r, r);
  R.topLeftCorner(k.nx, k.nx) = M;
  for (int t = 0; t < a + k.mc; ++t) {
    const Eigen::RowVectorXd row = t < a ? k.Jd.row(rest[t]) : k.Jc.row(t - a);
    R.block(k.nx + t, 0, 1, k.nx) = row;
    R.block(0, k.nx + t, k.nx, 1) = row.transpose();
    R(k.nx + t, k.nx + t) = t < a ? -(k.delta + 1.0 / k.sigmaS[rest[t]]) : -k.delta;
  }
  Spectrum s = spectrumOf(R);
  s.negative += inactive;
  return s;
}

/// The negative eigenvalues of a KKT system: m_d + m_c when W + Σx is definite (the construction
/// is checked against the reduction when that is reliable), the reduction's count otherwise.
int expectedNegative(const Kkt& k) {
  const Spectrum reduced = reducedInertia(k);
  if (!k.definite) {
    EXPECT_GT(reduced.separation, kReliable) << "reference inertia unreliable: pick another seed";
    return reduced.negative;
  }
  if (reduced.separation > kReliable) {
    EXPECT_EQ(reduced.negative, k.md + k.mc) << "test construction: W + Σx is definite";
  }
  return k.md + k.mc;
}

const char* const kHessianNames[] = {"diagonal", "banded", "indefinite"};

Case kktCase(const KktSpec& spec, Layout layout = Layout::Lower) {
  const Kkt k = randomKkt(spec);
  std::ostringstream name;
  name << "kkt nx " << spec.nx << " md " << spec.md << " mc " << spec.mc << " delta " << spec.delta
       << " " << kHessianNames[static_cast<int>(spec.hessian)]
       << (spec.regime == Regime::Moderate ? " moderate" : " near convergence") << " seed "
       << spec.seed;
  return {name.str(), toInput(assemble(k), layout, 1, spec.seed), expectedNegative(k),
          kIpoptTolerance};
}

// =============================================================================================
// minimumDegreeOrder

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
      const std::vector<int> order = minimumDegreeOrder(in.pattern());
      EXPECT_TRUE(isPermutation(order, n));
      EXPECT_EQ(order, minimumDegreeOrder(in.pattern()));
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
      const std::vector<int> order = minimumDegreeOrder(in.pattern());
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
      const std::vector<int> order = minimumDegreeOrder(in.pattern());
      ASSERT_TRUE(isPermutation(order, n));
      EXPECT_EQ(eliminate(graphOf(in), order).fill, 0);
    }
  }
}

// The header promises minimum degree on the explicit elimination graph. Replaying the order on
// that graph, every node taken must have the least degree among the nodes left (ties allowed).
TEST(LdlOrder, TakesANodeOfLeastDegreeAtEveryStep) {
  std::mt19937 rng(12);
  std::vector<std::pair<std::string, Input>> patterns;
  patterns.emplace_back("random n 40", toInput(fromDense(randomOffDiagonal(40, 0.1, rng))));
  patterns.emplace_back("random n 200", toInput(fromDense(randomOffDiagonal(200, 0.03, rng))));
  patterns.emplace_back("kkt", kktCase({20, 60, 4, 0.0, Hessian::Banded, Regime::Moderate, 13}).in);
  for (const auto& [name, in] : patterns) {
    SCOPED_TRACE(name);
    const std::vector<int> order = minimumDegreeOrder(in.pattern());
    ASSERT_TRUE(isPermutation(order, in.n));
    const Elimination e = eliminate(graphOf(in), order);
    EXPECT_EQ(e.worstExcess, 0) << "a node was taken with degree above the least";
    ::testing::Test::RecordProperty(name + " fill", std::to_string(e.fill));
  }
}

// In a KKT system a slack couples only to its own multiplier (degree 1); here every other node
// has degree ≥ 2 before and while the slacks go, so minimum degree takes all slacks first (the
// header's claim). How the multipliers and variables follow depends on the supports; recorded.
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
  const std::vector<int> order = minimumDegreeOrder(in.pattern());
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

// factor() must be right for any order it is given, not only minimum degree's: natural,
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
    const std::vector<int> order = minimumDegreeOrder(c.in.pattern());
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
// calling minimumDegreeOrder or factorSizes again. An interior-point-like sequence from moderate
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
  const std::vector<int> order = minimumDegreeOrder(in.pattern());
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
}  // namespace pemo::solvers::ldl
