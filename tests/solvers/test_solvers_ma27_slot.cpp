// pemo's LDLᵀ as Ipopt reaches it: through the MA27 routines of Ipopt's linear-solver loader
// (ma27id_ ... ma27cd_ in libipopt), called with the sizes and the retry protocol of Ipopt's
// Ma27TSolverInterface, after pemo has put its solver into that slot.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "ipopt/ldl_slot.hpp"

extern "C" {
void ma27id_(int* icntl, double* cntl);
void ma27ad_(int* n, int* nz, const int* irn, const int* icn, int* iw, int* liw, int* ikeep,
             int* iw1, int* nsteps, int* iflag, int* icntl, double* cntl, int* info, double* ops);
void ma27bd_(int* n, int* nz, const int* irn, const int* icn, double* a, int* la, int* iw, int* liw,
             int* ikeep, int* nsteps, int* maxfrt, int* iw1, int* icntl, double* cntl, int* info);
void ma27cd_(int* n, double* a, int* la, int* iw, int* liw, double* w, int* maxfrt, double* rhs,
             int* iw1, int* nsteps, int* icntl, double* cntl);
}

namespace pemo::solvers::detail {
namespace {

// One symmetric matrix as Ipopt hands it over: lower-triangle triplets, 1-based.
struct Matrix {
  Eigen::MatrixXd dense;
  std::vector<int> irn, icn;
  std::vector<double> values;
};

Matrix fromDense(const Eigen::MatrixXd& a) {
  Matrix m{a, {}, {}, {}};
  for (int j = 0; j < a.cols(); ++j) {
    for (int i = j; i < a.rows(); ++i) {
      if (a(i, j) == 0 && i != j) continue;
      m.irn.push_back(i + 1);
      m.icn.push_back(j + 1);
      m.values.push_back(a(i, j));
    }
  }
  return m;
}

// The state Ma27TSolverInterface keeps for one pattern.
struct Slot {
  int n = 0, nz = 0, nsteps = 0, maxfrt = 0;
  int icntl[30];
  double cntl[5];
  std::vector<int> ikeep, iw;
  std::vector<double> a;
  int info[20];

  // MA27AD, then Ipopt's allocation: la = max(nz, factor INFO(5)), liw = factor INFO(6).
  void analyse(const Matrix& m, double factor = 5.0) {
    n = static_cast<int>(m.dense.rows());
    nz = static_cast<int>(m.values.size());
    ma27id_(icntl, cntl);
    int liw = 2 * (2 * nz + 3 * n + 1);
    iw.assign(static_cast<std::size_t>(liw), 0);
    ikeep.assign(3 * static_cast<std::size_t>(n), 0);
    std::vector<int> iw1(2 * static_cast<std::size_t>(n));
    int iflag = 0;
    double ops = 0;
    ma27ad_(&n, &nz, m.irn.data(), m.icn.data(), iw.data(), &liw, ikeep.data(), iw1.data(), &nsteps,
            &iflag, icntl, cntl, info, &ops);
    iw.assign(static_cast<std::size_t>(factor * info[5]), 0);
    a.assign(static_cast<std::size_t>(std::max<double>(nz, factor * info[4])), 0.0);
  }

  // MA27BD on m's values with pivot tolerance `tolerance`; returns INFO(1).
  int factor(const Matrix& m, double tolerance = 1e-8) {
    std::copy(m.values.begin(), m.values.end(), a.begin());
    cntl[0] = tolerance;
    int la = static_cast<int>(a.size()), liw = static_cast<int>(iw.size());
    std::vector<int> iw1(2 * static_cast<std::size_t>(n));
    ma27bd_(&n, &nz, m.irn.data(), m.icn.data(), a.data(), &la, iw.data(), &liw, ikeep.data(),
            &nsteps, &maxfrt, iw1.data(), icntl, cntl, info);
    return info[0];
  }

  // factor() with Ipopt's answer to INFO(1) = -4 / -3 (A / IW too small, the size needed in
  // INFO(2)): grow that array and factor again. Returns every INFO(1) in turn.
  std::vector<int> factorGrowing(const Matrix& m) {
    std::vector<int> statuses{factor(m)};
    while (statuses.size() < 8 && (statuses.back() == -4 || statuses.back() == -3)) {
      if (statuses.back() == -4) {
        EXPECT_GT(info[1], static_cast<int>(a.size()));
        a.resize(static_cast<std::size_t>(info[1]));
      } else {
        EXPECT_GT(info[1], static_cast<int>(iw.size()));
        iw.resize(static_cast<std::size_t>(info[1]));
      }
      statuses.push_back(factor(m));
    }
    return statuses;
  }

  Eigen::VectorXd solve(const Eigen::VectorXd& b) {
    Eigen::VectorXd x = b;
    std::vector<double> w(static_cast<std::size_t>(maxfrt));
    std::vector<int> iw1(static_cast<std::size_t>(nsteps));
    int la = static_cast<int>(a.size()), liw = static_cast<int>(iw.size());
    ma27cd_(&n, a.data(), &la, iw.data(), &liw, w.data(), &maxfrt, x.data(), iw1.data(), &nsteps,
            icntl, cntl);
    return x;
  }
};

int negativeEigenvalues(const Eigen::MatrixXd& a) {
  return static_cast<int>(
      (Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues().array() < 0).count());
}

void expectSolves(Slot& slot, const Matrix& m) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int r = 0; r < 3; ++r) {
    Eigen::VectorXd b(slot.n);
    for (int i = 0; i < slot.n; ++i) b[i] = u(rng);
    const Eigen::VectorXd x = slot.solve(b);
    const double backward = (m.dense * x - b).norm() / (m.dense.norm() * x.norm() + b.norm());
    EXPECT_LE(backward, 1e-13) << "right-hand side " << r;
  }
}

// An Ipopt augmented system: variables x with a positive diagonal, inequality rows with slacks
// s (Σs) and multipliers y, each row touching `width` consecutive variables. Σs of `active`
// rows is large (an active bound near the end of a solve), of the others tiny.
Eigen::MatrixXd kkt(int nx, int rows, int width, double activeSigma, double inactiveSigma,
                    int activeEvery, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = nx + 2 * rows;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < nx; ++i) a(i, i) = 0.5 + std::abs(u(rng));
  for (int r = 0; r < rows; ++r) {
    const int s = nx + r, y = nx + rows + r;
    a(s, s) = r % activeEvery == 0 ? activeSigma : inactiveSigma;
    a(s, y) = a(y, s) = -1;
    const int first = r * (nx - width) / std::max(1, rows - 1);
    for (int k = first; k < first + width; ++k) a(y, k) = a(k, y) = 10 * u(rng);
  }
  return a;
}

class SolversMa27Slot : public ::testing::Test {
 protected:
  void SetUp() override { installPemoLinearSolver(); }
};

TEST_F(SolversMa27Slot, FactorsAndSolvesAnIpoptSystemWithItsInertia) {
  const Matrix m = fromDense(kkt(48, 300, 12, 1e9, 1e-9, 7, 1));
  Slot slot;
  slot.analyse(m);
  ASSERT_EQ(slot.info[0], 0);
  ASSERT_EQ(slot.factor(m), 0);
  EXPECT_EQ(slot.info[14], negativeEigenvalues(m.dense));
  EXPECT_EQ(slot.info[14], 300) << "one negative eigenvalue per row";
  expectSolves(slot, m);
}

// Ipopt refactors into the same arrays every iteration, with new values.
TEST_F(SolversMa27Slot, RefactorsNewValuesInTheSameArrays) {
  const Matrix first = fromDense(kkt(30, 120, 10, 1e8, 1e-6, 5, 2));
  const Matrix second = fromDense(kkt(30, 120, 10, 1e2, 1e-2, 3, 3));
  ASSERT_EQ(first.irn, second.irn);
  Slot slot;
  slot.analyse(first);
  ASSERT_EQ(slot.factor(first), 0);
  expectSolves(slot, first);
  ASSERT_EQ(slot.factor(second), 0);
  EXPECT_EQ(slot.info[14], negativeEigenvalues(second.dense));
  expectSolves(slot, second);
}

// INFO(1) = -4 (A too small) and -3 (IW too small) name the size needed in INFO(2); Ipopt
// grows the array and factors again.
TEST_F(SolversMa27Slot, AsksForMoreStorageAndSucceedsWithIt) {
  const Matrix m = fromDense(kkt(40, 200, 10, 1e9, 1e-9, 4, 4));
  Slot slot;
  slot.analyse(m);
  slot.a.resize(static_cast<std::size_t>(slot.nz) + 10);
  std::vector<int> statuses = slot.factorGrowing(m);
  EXPECT_EQ(statuses.front(), -4);
  ASSERT_EQ(statuses.back(), 0);
  expectSolves(slot, m);

  slot.iw.resize(5);
  statuses = slot.factorGrowing(m);
  EXPECT_EQ(statuses.front(), -3);
  ASSERT_EQ(statuses.back(), 0);
  expectSolves(slot, m);
}

// Every row active: after its slack, a multiplier's pivot is -1/Σs = -1e-9 against Jacobian
// entries of order 10, so each one fails the threshold test and moves to the dense block,
// which outgrows what the analysis reserved (64 beyond the root clique): the factorization asks
// for more, as often as it takes.
TEST_F(SolversMa27Slot, DelayedPivotsBeyondTheReserveGetMoreRoom) {
  const int rows = 150;
  const Matrix m = fromDense(kkt(48, rows, 12, 1e9, 1e9, 1, 5));
  Slot slot;
  slot.analyse(m, 1.0);
  const std::vector<int> statuses = slot.factorGrowing(m);
  EXPECT_GT(statuses.size(), 1u) << "the reserve was enough: this test no longer covers growth";
  ASSERT_EQ(statuses.back(), 0);
  EXPECT_EQ(slot.info[14], rows);
  expectSolves(slot, m);
}

// INFO(1) = 3 with INFO(2) the rank: Ipopt then regularizes the system.
TEST_F(SolversMa27Slot, ReportsASingularMatrixWithItsRank) {
  Eigen::MatrixXd a = kkt(10, 20, 4, 1.0, 1.0, 2, 6);
  a.row(3).setZero();
  a.col(3).setZero();
  const Matrix m = fromDense(a);
  Slot slot;
  slot.analyse(m);
  ASSERT_EQ(slot.factor(m), 3);
  EXPECT_EQ(slot.info[1], static_cast<int>(a.rows()) - 1);
}

// An index outside 1..N is MA27's warning 1, which Ipopt treats as an error in its Jacobian.
TEST_F(SolversMa27Slot, FlagsAnIndexOutOfRange) {
  Matrix m = fromDense(Eigen::MatrixXd::Identity(4, 4));
  m.irn.push_back(9);
  m.icn.push_back(1);
  m.values.push_back(1.0);
  Slot slot;
  slot.analyse(m);
  EXPECT_EQ(slot.info[0], 1);
  EXPECT_EQ(slot.info[1], 1);
}

// The analysis of a pattern is found again by the id in its IKEEP, whatever was analysed in
// between, also after more patterns than the cache holds.
TEST_F(SolversMa27Slot, KeepsEachPatternsAnalysisApart) {
  std::vector<Matrix> matrices;
  std::vector<Slot> slots(12);
  for (int k = 0; k < 12; ++k) {
    matrices.push_back(fromDense(kkt(8 + k, 20 + 3 * k, 4, 1e6, 1e-6, 3, 10u + k)));
    slots[k].analyse(matrices[k]);
  }
  for (int k : {0, 11, 5, 0}) {
    ASSERT_EQ(slots[k].factor(matrices[k]), 0) << "pattern " << k;
    EXPECT_EQ(slots[k].info[14], negativeEigenvalues(matrices[k].dense)) << "pattern " << k;
    expectSolves(slots[k], matrices[k]);
  }
}

}  // namespace
}  // namespace pemo::solvers::detail
