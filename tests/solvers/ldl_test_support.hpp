// What the tests of the sparse symmetric-indefinite LDLᵀ that solves Ipopt's KKT systems
// (solvers/src/ldl) share: test matrices, their references, and a harness around the library.
//
// Every expected value comes from an independent reference: the dense matrix the triplets
// describe (by the header's rules) and Eigen for residuals, Eigen::SelfAdjointEigenSolver for the
// number of negative eigenvalues (or, where the matrix is too ill-conditioned for that, a block
// elimination whose inertia follows from Sylvester's law), and a symbolic elimination written
// here for the orderings. Every array handed to the library has a guard zone of sentinels after
// its end, checked after every call.

#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "ldl/kkt_ldl.hpp"

namespace pemo::solvers::ldl::test {

// Pivot tolerances: Ipopt's default for its MA27/MA57 interfaces, and MA27's own default.
inline constexpr double kIpoptTolerance = 1e-8;
inline constexpr double kTolerance = 0.1;
// The normwise backward error of a stable LDLᵀ is O(n ε ρ) with a small growth ρ; 1e-12 is about
// 4500 ε (n ≤ 1060 here).
inline constexpr double kBackward = 1e-12;
// Eigen's eigenvalues are accurate to about n ε max|λ| (≤ 2.4e-13 max|λ| here): an eigenvalue
// count is trusted when min|λ| / max|λ| exceeds this, a margin of 400.
inline constexpr double kReliable = 1e-10;
inline constexpr int kDelayed = 4;    // the `delayed` the helpers pass to factorSizes()
inline constexpr int kMaxCalls = 64;  // factor() calls before the retry loop gives up
inline constexpr int kGuard = 16;     // sentinel elements after every array handed to the library

// ---------------------------------------------------------------------------------------------
// Random numbers

/// A standard normal sample.
double normal(std::mt19937& rng);
/// A sample uniform on [lo, hi).
double uniform(std::mt19937& rng, double lo, double hi);
/// A sample whose logarithm is uniform: spread evenly over the decades from lo to hi.
double logUniform(std::mt19937& rng, double lo, double hi);
/// True with probability p.
bool chance(std::mt19937& rng, double p);
/// A random permutation of 0..n-1.
std::vector<int> randomPermutation(int n, std::mt19937& rng);
/// The identity permutation 0..n-1.
std::vector<int> naturalOrder(int n);
/// Whether p holds each of 0..n-1 exactly once.
bool isPermutation(const std::vector<int>& p, int n);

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
SymMatrix fromDense(const Eigen::MatrixXd& A, bool diagonal = true);

/// S with every entry in the rows and columns `indices` removed (keepPattern false: the indices
/// appear in no triplet) or set to zero (keepPattern true: explicit zeros).
SymMatrix zeroRows(SymMatrix S, const std::vector<int>& indices, bool keepPattern);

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

enum class Layout { Lower, Upper, Mixed, Split };
inline constexpr const char* kLayoutNames[] = {"lower", "upper", "mixed", "split"};

/// A as triplets: every entry in the lower triangle, the upper, a random one (Mixed), or (Split)
/// about half of them as two parts that sum to the entry, each part in a random triangle. Mixed
/// and Split also shuffle the triplets.
Input toInput(const SymMatrix& A, Layout layout = Layout::Lower, int base = 0, unsigned seed = 1);

/// Appends triplets outside 0..n-1 (after the base shift) with huge values; the header says
/// they are ignored.
void addOutOfRange(Input& in, std::mt19937& rng);

/// The matrix the triplets describe by the header's rules: (i, j) and (j, i) name the same
/// entry, duplicates sum, out-of-range triplets are ignored.
Eigen::MatrixXd denseOf(const Input& in);

// ---------------------------------------------------------------------------------------------
// References: inertia and backward error

struct Spectrum {
  int negative = 0;
  double separation = 1.0;  // min|λ| / max|λ|: how far the count is from changing
};

/// The number of negative eigenvalues of A by Eigen, and how far that count is from changing.
Spectrum spectrumOf(const Eigen::MatrixXd& A);

/// ||A x − b|| / (||A|| ||x|| + ||b||) in the ∞-norm; infinite when x is not finite.
double backwardError(const Eigen::MatrixXd& A, const Eigen::VectorXd& x, const Eigen::VectorXd& b);

// ---------------------------------------------------------------------------------------------
// Symbolic elimination, to judge orderings independently of factor()

struct Graph {
  int n = 0;
  std::vector<std::vector<char>> adj;
};

/// The adjacency graph of the triplets' pattern (off-diagonal, in-range entries).
Graph graphOf(const Input& in);

struct Elimination {
  long fill = 0;            // edges the elimination adds
  std::vector<int> parent;  // elimination tree (-1 at a root)
  int worstExcess = 0;      // max over steps of (degree of the node taken − least degree left)
};

/// Replays the elimination of g in `order`: its fill, elimination tree and degree excess.
Elimination eliminate(Graph g, const std::vector<int>& order);

// ---------------------------------------------------------------------------------------------
// Calling the library: guarded arrays, the retry protocol, solves

/// The sentinel written into guard zones: a quiet NaN with a payload for doubles.
double sentinel(double);
/// The sentinel written into guard zones of int arrays.
int sentinel(int);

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

/// FactorInfo as one line of text, for failure messages and recorded properties.
std::string describe(const FactorInfo& info);

/// The order (amdOrder unless given), factorSizes(delayed) and arrays of that size.
Factorization prepare(const Input& in, int delayed, std::vector<int> order = {});

/// One factor() call, checking the guard zones and what FactorInfo promises.
FactorInfo factorOnce(Factorization& f, const Input& in, double tolerance);

/// The retry protocol: on NeedMoreDoubles / NeedMoreInts grow that array to `required` (which
/// must exceed what it had) and factor again.
void factorWithRetry(Factorization& f, const Input& in, double tolerance);

/// order → factorSizes(delayed) → allocate → factor, retrying as the protocol says.
Factorization factorize(const Input& in, double tolerance, int delayed = kDelayed,
                        std::vector<int> order = {});

/// x = A⁻¹ b by solve(), with guard zones after rhs and work and work filled with NaN (it is
/// scratch: reading it before writing it shows in x).
Eigen::VectorXd solveWith(const Factorization& f, const Eigen::VectorXd& b);

/// Solves several right-hand sides (random, A x for a random x, a unit vector, entries graded
/// over 12 decades) to the backward-error bound, after `refinementSteps` steps of iterative
/// refinement, and A⁻¹ 0 = 0 exactly. Returns the worst error.
double expectSolves(const Eigen::MatrixXd& A, const Factorization& f, unsigned seed,
                    double bound = kBackward, int refinementSteps = 0);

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
                                     std::vector<int> order = {});

/// Records f's pivots, factor() calls and array sizes as the test property `key`.
void recordPivots(const std::string& key, const Factorization& f);

// ---------------------------------------------------------------------------------------------
// Test matrices

/// Symmetric, zero diagonal, N(0,1) off-diagonal entries at `density`.
Eigen::MatrixXd randomOffDiagonal(int n, double density, std::mt19937& rng);

/// Positive definite with ~10 % density: strictly diagonally dominant, or R shifted just past its
/// least eigenvalue (definite, far from dominant: small pivots next to large entries).
Case spdCase(int n, bool dominant, Layout layout, int base, unsigned seed);

/// Random signs on the diagonal, |a_ii| = weight × (off-diagonal row sum) + U(0.5, 1.5). With
/// weight ≥ 1 it is strictly dominant and has as many negative eigenvalues as negative diagonal
/// entries; below 1 Eigen gives the count (and must be reliable).
Case indefiniteCase(int n, double weight, double density, Layout layout, int base, unsigned seed);

/// [0 Bᵀ; B 0] with B square (h x h), sparse and nonsingular: eigenvalues ±σ(B), so h negative.
/// The zero diagonal is in the pattern or not.
Case saddleCase(int h, bool diagonalInPattern, unsigned seed);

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

/// A random KKT system as `spec` describes it (sizes, δ, Hessian kind, regime, seed).
Kkt randomKkt(const KktSpec& spec);

/// The KKT matrix's lower triangle, with Ipopt's duplicates and explicit zeros.
SymMatrix assemble(const Kkt& k);

/// The negative eigenvalues of a KKT system: m_d + m_c when W + Σx is definite (the construction
/// is checked against the reduction when that is reliable), the reduction's count otherwise.
int expectedNegative(const Kkt& k);

inline constexpr const char* kHessianNames[] = {"diagonal", "banded", "indefinite"};

/// A random KKT system as a Case: base-1 triplets in `layout`, its inertia, Ipopt's tolerance.
Case kktCase(const KktSpec& spec, Layout layout = Layout::Lower);

}  // namespace pemo::solvers::ldl::test
