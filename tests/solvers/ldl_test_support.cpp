// The shared support of the LDLᵀ tests: see ldl_test_support.hpp.

#include "ldl_test_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace pemo::solvers::ldl::test {
namespace {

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

Eigen::VectorXd rowAbsSums(const Eigen::MatrixXd& A) {
  return A.cwiseAbs().rowwise().sum();
}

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

}  // namespace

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

SymMatrix fromDense(const Eigen::MatrixXd& A, bool diagonal) {
  SymMatrix S;
  S.n = static_cast<int>(A.rows());
  for (int j = 0; j < S.n; ++j)
    for (int i = j; i < S.n; ++i)
      if (A(i, j) != 0.0 || (i == j && diagonal)) S.add(i, j, A(i, j));
  return S;
}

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

Input toInput(const SymMatrix& A, Layout layout, int base, unsigned seed) {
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

void addOutOfRange(Input& in, std::mt19937& rng) {
  const int n = in.n;
  const int bad[][2] = {{n, 0}, {0, n}, {-1, 0}, {n + 7, n + 7}, {-5, -5}, {n - 1, n}};
  for (const auto& rc : bad) in.push(rc[0], rc[1], 1e30);
  shuffle(in, rng);
}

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

Spectrum spectrumOf(const Eigen::MatrixXd& A) {
  if (A.rows() == 0) return {};
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A, Eigen::EigenvaluesOnly);
  const Eigen::VectorXd l = eig.eigenvalues();
  const double largest = l.cwiseAbs().maxCoeff();
  return {static_cast<int>((l.array() < 0.0).count()),
          largest > 0.0 ? l.cwiseAbs().minCoeff() / largest : 0.0};
}

double backwardError(const Eigen::MatrixXd& A, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
  if (!x.allFinite()) return std::numeric_limits<double>::infinity();
  const double normA = A.cwiseAbs().rowwise().sum().maxCoeff();
  const double scale = normA * x.lpNorm<Eigen::Infinity>() + b.lpNorm<Eigen::Infinity>();
  const double r = (A * x - b).lpNorm<Eigen::Infinity>();
  return scale > 0.0 ? r / scale : r;
}

// ---------------------------------------------------------------------------------------------
// Symbolic elimination, to judge orderings independently of factor()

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

std::string describe(const FactorInfo& info) {
  static const char* const names[] = {"Ok", "Singular", "NeedMoreDoubles", "NeedMoreInts"};
  const int s = static_cast<int>(info.status);
  std::ostringstream out;
  out << "status " << (s >= 0 && s < 4 ? names[s] : "?") << ", negative " << info.negative
      << ", rank " << info.rank << ", twoByTwo " << info.twoByTwo << ", dense " << info.dense
      << ", required " << info.required;
  return out.str();
}

Factorization prepare(const Input& in, int delayed, std::vector<int> order) {
  Factorization f;
  f.order = order.empty() ? amdOrder(in.pattern()) : std::move(order);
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

Factorization factorize(const Input& in, double tolerance, int delayed, std::vector<int> order) {
  Factorization f = prepare(in, delayed, std::move(order));
  factorWithRetry(f, in, tolerance);
  return f;
}

Eigen::VectorXd solveWith(const Factorization& f, const Eigen::VectorXd& b) {
  const long n = b.size();
  Guarded<double> rhs(n, 0.0), work(n, std::numeric_limits<double>::quiet_NaN());
  std::copy(b.data(), b.data() + n, rhs.data());
  solve(f.doubles.data(), f.ints.data(), rhs.data(), work.data());
  EXPECT_TRUE(rhs.intact()) << "solve() wrote past rhs[n - 1]";
  EXPECT_TRUE(work.intact()) << "solve() wrote past work[n - 1]";
  return Eigen::Map<const Eigen::VectorXd>(rhs.data(), n);
}

double expectSolves(const Eigen::MatrixXd& A, const Factorization& f, unsigned seed, double bound,
                    int refinementSteps) {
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

Factorization expectFactorsAndSolves(const Case& c, int delayed, std::vector<int> order) {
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

Eigen::MatrixXd randomOffDiagonal(int n, double density, std::mt19937& rng) {
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = j + 1; i < n; ++i)
      if (chance(rng, density)) R(i, j) = R(j, i) = normal(rng);
  return R;
}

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

// ---------------------------------------------------------------------------------------------
// Ipopt's augmented system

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

Case kktCase(const KktSpec& spec, Layout layout) {
  const Kkt k = randomKkt(spec);
  std::ostringstream name;
  name << "kkt nx " << spec.nx << " md " << spec.md << " mc " << spec.mc << " delta " << spec.delta
       << " " << kHessianNames[static_cast<int>(spec.hessian)]
       << (spec.regime == Regime::Moderate ? " moderate" : " near convergence") << " seed "
       << spec.seed;
  return {name.str(), toInput(assemble(k), layout, 1, spec.seed), expectedNegative(k),
          kIpoptTolerance};
}

}  // namespace pemo::solvers::ldl::test
