#include "ldl/kkt_ldl.hpp"

#include <algorithm>
#include <cmath>

#include "ldl/bunch_kaufman.hpp"
#include "ldl/symbolic.hpp"

namespace pemo::solvers::ldl {

namespace {

// What factor() writes and solve() reads. ints: a header, then the order, L's pattern, the
// pivot steps and the dense block's rows; doubles: D⁻¹ of the sparse pivots, L's unscaled
// entries (C of C B⁻¹) and the dense block.
enum Header { kN, kNnz, kSteps, kDense, kCapacity, kHeader };

struct Layout {
  int n, nnz, capacity;
  // ints
  long order() const { return kHeader; }
  long columnStart() const { return order() + n; }
  long rowIndex() const { return columnStart() + n + 1; }
  long stepNode() const { return rowIndex() + nnz; }
  long stepPartner() const { return stepNode() + n; }
  long denseRow() const { return stepPartner() + n; }
  long denseKind() const { return denseRow() + capacity; }
  long ints() const { return denseKind() + capacity; }
  // doubles
  long inverse() const { return 0; }
  long offInverse() const { return n; }
  long entries() const { return 2L * n; }
  long dense() const { return entries() + nnz; }
  long doubles() const { return dense() + long(capacity) * capacity; }
};

// The least a request for more storage adds to the dense block's order.
constexpr int kGrowth = 16;

// The largest dense block the arrays hold.
int capacityFor(int n, int nnz, long doubleCount, long intCount) {
  const Layout none{n, nnz, 0};
  if (intCount < none.ints() || doubleCount < none.doubles()) return -1;
  const long byInts = (intCount - none.ints()) / 2;
  const long room = doubleCount - none.doubles();
  long byDoubles = static_cast<long>(std::sqrt(static_cast<double>(room)));
  while (byDoubles * byDoubles > room) --byDoubles;
  while ((byDoubles + 1) * (byDoubles + 1) <= room) ++byDoubles;
  return static_cast<int>(std::min<long>({byInts, byDoubles, n}));
}

// The numeric factorization over the arrays, with the state that solve() does not need.
class Factorizer {
 public:
  Factorizer(const Symbolic& s, double tolerance, double* doubles, int* ints, int capacity)
      : s_(s),
        n_(static_cast<int>(s.parent.size())),
        tol_(tolerance),
        lay_{n_, s.nnz(), capacity},
        ints_(ints),
        doubles_(doubles),
        rows_(ints + lay_.rowIndex()),
        starts_(ints + lay_.columnStart()),
        entries_(doubles + lay_.entries()),
        dense_(doubles + lay_.dense()),
        diagonal_(static_cast<std::size_t>(n_), 0.0),
        column_(static_cast<std::size_t>(n_), 0.0),
        weights_(static_cast<std::size_t>(n_), 0.0),
        partners_(static_cast<std::size_t>(n_), 0.0),
        seconds_(static_cast<std::size_t>(n_), 0.0),
        denseIndex_(static_cast<std::size_t>(n_), -1),
        gatherIndex_(static_cast<std::size_t>(n_), 0),
        gatherWeight_(static_cast<std::size_t>(n_), 0.0),
        done_(static_cast<std::size_t>(n_), 0),
        pending_(static_cast<std::size_t>(n_), 0) {}

  FactorInfo run(const double* values) {
    std::copy(s_.columnStart.begin(), s_.columnStart.end(), starts_);
    std::copy(s_.rowIndex.begin(), s_.rowIndex.end(), rows_);
    std::fill(entries_, entries_ + s_.nnz(), 0.0);
    scatter(values);
    for (int k = 0; k < n_; ++k) {
      if (s_.parent[k] >= 0) ++pending_[s_.parent[k]];
    }
    for (int k = s_.cliqueStart(); k < n_; ++k) {
      if (!done_[k] && !promote(k)) return overflow();
    }
    for (int p = 0; p < n_; ++p) {
      if (done_[p]) continue;
      if (pivotOne(p) || pivotTwo(p)) continue;
      if (!promote(p)) return overflow();
    }
    return finish();
  }

 private:
  int begin(int k) const { return starts_[k]; }
  int end(int k) const { return starts_[k + 1]; }
  double& denseAt(int i, int j) {
    return dense_[long(std::max(i, j)) * lay_.capacity + std::min(i, j)];
  }

  void scatter(const double* values) {
    const int nz = static_cast<int>(s_.slot.size());
    for (int k = 0; k < nz; ++k) {
      const int slot = s_.slot[k];
      if (slot >= 0) {
        entries_[slot] += values[k];
      } else if (slot != Symbolic::kIgnored) {
        diagonal_[Symbolic::diagonalOf(slot)] += values[k];
      }
    }
  }

  double columnMax(int k, int from) const {
    double m = 0;
    for (int a = begin(k) + from; a < end(k); ++a) m = std::max(m, std::abs(entries_[a]));
    return m;
  }

  void retire(int k) {
    done_[k] = 1;
    if (s_.parent[k] >= 0) --pending_[s_.parent[k]];
  }

  // a_ij -= weights_i column_j for i <= j in the pattern of column k: with column_ = c (the
  // pivot's column) and weights_ = c / d the Schur complement update of a 1 x 1 pivot; a 2 x 2
  // pivot takes two such updates.
  void update(int k) {
    for (int a = begin(k); a < end(k); ++a) {
      const int i = rows_[a];
      // The pattern lies on k's path to the root and a dense row's ancestors are dense: the
      // rest of the column is in the dense block.
      if (denseIndex_[i] >= 0) return updateDense(a, end(k));
      const double w = weights_[i];
      if (w == 0) continue;
      diagonal_[i] -= w * column_[i];
      if (!s_.relative.empty()) {
        const long base = s_.relativeStart[a] - (a + 1);
        for (int b = a + 1; b < end(k); ++b)
          entries_[s_.relative[base + b]] -= w * column_[rows_[b]];
        continue;
      }
      int slot = begin(i);
      for (int b = a + 1; b < end(k); ++b) {
        const int j = rows_[b];
        while (rows_[slot] < j) ++slot;
        entries_[slot] -= w * column_[j];
      }
    }
  }

  // update() on the dense rows rows_[first, last): entry (a, b), a <= b, less w_a c_b. By rows
  // of the lower triangle (b outer), so that where the rows' dense indices run consecutively,
  // as the clique's do, the inner loop runs along memory.
  void updateDense(int first, int last) {
    const int count = last - first;
    for (int t = 0; t < count; ++t) {
      const int i = rows_[first + t];
      gatherIndex_[t] = denseIndex_[i];
      gatherWeight_[t] = weights_[i];
    }
    const int d0 = gatherIndex_[0];
    const bool consecutive = gatherIndex_[count - 1] - d0 == count - 1 &&
                             std::is_sorted(gatherIndex_.begin(), gatherIndex_.begin() + count);
    const double* w = gatherWeight_.data();
    for (int b = 0; b < count; ++b) {
      const double c = column_[rows_[first + b]];
      if (consecutive) {
        double* row = dense_ + long(d0 + b) * lay_.capacity + d0;
        for (int a = 0; a <= b; ++a) row[a] -= w[a] * c;
      } else {
        for (int a = 0; a <= b; ++a) denseAt(gatherIndex_[a], gatherIndex_[b]) -= w[a] * c;
      }
    }
  }

  bool pivotOne(int p) {
    const double d = diagonal_[p];
    if (d == 0 || std::abs(d) < tol_ * columnMax(p, 0)) return false;
    for (int a = begin(p); a < end(p); ++a) {
      column_[rows_[a]] = entries_[a];
      weights_[rows_[a]] = entries_[a] / d;
    }
    update(p);
    clearWork(p);
    doubles_[lay_.inverse() + p] = 1.0 / d;
    if (d < 0) ++negative_;
    step(p, -1);
    retire(p);
    return true;
  }

  // The 2 x 2 pivot of p with its parent q, taken when q has no other child left (so its row is
  // complete), with MA27's test: |B⁻¹| times the largest entries outside B <= 1 / tolerance.
  bool pivotTwo(int p) {
    const int q = s_.parent[p];
    if (q < 0 || done_[q] || pending_[q] != 1) return false;
    const double a = diagonal_[p], b = entries_[begin(p)], c = diagonal_[q];
    const double det = a * c - b * b;
    if (det == 0) return false;
    const double mp = columnMax(p, 1), mq = columnMax(q, 0);
    const double bound = std::abs(det) / std::max(tol_, 1e-300);
    if (std::abs(c) * mp + std::abs(b) * mq > bound || std::abs(b) * mp + std::abs(a) * mq > bound)
      return false;
    // Rows of p beyond q lie in q's pattern; C B⁻¹ gives the weights of q's column update.
    for (int e = begin(p) + 1; e < end(p); ++e) partners_[rows_[e]] = entries_[e];
    for (int e = begin(q); e < end(q); ++e) {
      const int i = rows_[e];
      const double cp = partners_[i], cq = entries_[e];
      const double lp = (c * cp - b * cq) / det, lq = (a * cq - b * cp) / det;
      column_[i] = cq;
      weights_[i] = lq;
      seconds_[i] = lp;
    }
    // A -= [cp cq] B⁻¹ [cp cq]ᵀ: two rank-one updates over q's pattern, by cq and by cp.
    update(q);
    for (int e = begin(q); e < end(q); ++e) {
      column_[rows_[e]] = partners_[rows_[e]];
      weights_[rows_[e]] = seconds_[rows_[e]];
    }
    update(q);
    clearWork(q);
    for (int e = begin(p) + 1; e < end(p); ++e) partners_[rows_[e]] = 0;
    doubles_[lay_.inverse() + p] = c / det;
    doubles_[lay_.inverse() + q] = a / det;
    doubles_[lay_.offInverse() + p] = -b / det;
    negative_ += det < 0 ? 1 : (a < 0 ? 2 : 0);
    ++twoByTwo_;
    step(p, q);
    done_[p] = 1;
    retire(q);
    return true;
  }

  // Moves p and its ancestors to the dense block; false when it is full.
  bool promote(int p) {
    int last = p;
    for (int k = p; k >= 0 && denseIndex_[k] < 0; k = s_.parent[k]) {
      if (denseCount_ == lay_.capacity) return false;
      denseIndex_[k] = denseCount_;
      ints_[lay_.denseRow() + denseCount_] = k;
      std::fill(dense_ + long(denseCount_) * lay_.capacity,
                dense_ + long(denseCount_) * lay_.capacity + denseCount_ + 1, 0.0);
      ++denseCount_;
      last = k;
    }
    for (int k = p;; k = s_.parent[k]) {
      denseAt(denseIndex_[k], denseIndex_[k]) = diagonal_[k];
      for (int a = begin(k); a < end(k); ++a) {
        denseAt(denseIndex_[k], denseIndex_[rows_[a]]) = entries_[a];
      }
      retire(k);
      if (k == last) break;
    }
    return true;
  }

  void step(int p, int q) {
    ints_[lay_.stepNode() + steps_] = p;
    ints_[lay_.stepPartner() + steps_] = q;
    ++steps_;
  }

  FactorInfo finish() {
    const int m = denseCount_, ld = lay_.capacity;
    int* kind = ints_ + lay_.denseKind();
    const DenseCount dc = bunchKaufman(dense_, m, ld, kind, ints_ + lay_.denseRow());
    ints_[kN] = n_;
    ints_[kNnz] = s_.nnz();
    ints_[kSteps] = steps_;
    ints_[kDense] = m;
    ints_[kCapacity] = ld;
    for (int k = 0; k < n_; ++k) ints_[lay_.order() + s_.permutedIndex[k]] = k;
    FactorInfo info;
    info.negative = negative_ + dc.negative;
    info.rank = n_ - dc.zero;
    info.twoByTwo = twoByTwo_ + dc.twoByTwo;
    info.dense = m;
    info.status = dc.zero > 0 ? FactorStatus::Singular : FactorStatus::Ok;
    return info;
  }

  // The dense block is full: ask for twice its capacity.
  FactorInfo overflow() const {
    FactorInfo info;
    info.status = FactorStatus::NeedMoreDoubles;
    info.dense = std::min(n_, std::max(2 * lay_.capacity, lay_.capacity + kGrowth));
    return info;
  }

  void clearWork(int k) {
    for (int a = begin(k); a < end(k); ++a) {
      column_[rows_[a]] = 0;
      weights_[rows_[a]] = 0;
      seconds_[rows_[a]] = 0;
    }
  }

  const Symbolic& s_;
  int n_;
  double tol_;
  Layout lay_;
  int* ints_;
  double* doubles_;
  int* rows_;
  int* starts_;
  double* entries_;
  double* dense_;
  std::vector<double> diagonal_, column_, weights_, partners_, seconds_;
  std::vector<int> denseIndex_, gatherIndex_;
  std::vector<double> gatherWeight_;
  std::vector<char> done_;
  std::vector<int> pending_;
  int denseCount_ = 0, steps_ = 0, negative_ = 0, twoByTwo_ = 0;
};

}  // namespace

Sizes factorSizes(const Symbolic& s, int delayed) {
  const int n = static_cast<int>(s.parent.size());
  const int capacity = std::min(n, n - s.cliqueStart() + std::max(delayed, 0));
  const Layout lay{n, s.nnz(), capacity};
  return Sizes{lay.doubles(), lay.ints()};
}

Sizes factorSizes(const Triplets& pattern, const int* order, int delayed) {
  Symbolic s;
  analyse(pattern, order, s);
  return factorSizes(s, delayed);
}

FactorInfo factor(const Symbolic& s, const double* values, double pivotTolerance, double* doubles,
                  long doubleCount, int* ints, long intCount) {
  const int n = static_cast<int>(s.parent.size());
  const int clique = n - s.cliqueStart();
  const int capacity = capacityFor(n, s.nnz(), doubleCount, intCount);
  FactorInfo info;
  if (capacity >= clique) {
    Factorizer f(s, pivotTolerance, doubles, ints, capacity);
    info = f.run(values);
    if (info.status != FactorStatus::NeedMoreDoubles) return info;
  } else {
    info.dense = std::min(n, std::max(2 * std::max(capacity, 0), clique + kGrowth));
  }
  const Layout wanted{n, s.nnz(), info.dense};
  const bool shortOfInts = wanted.ints() > intCount;
  info.status = shortOfInts ? FactorStatus::NeedMoreInts : FactorStatus::NeedMoreDoubles;
  info.required = shortOfInts ? wanted.ints() : wanted.doubles();
  return info;
}

FactorInfo factor(const Triplets& pattern, const double* values, const int* order,
                  double pivotTolerance, double* doubles, long doubleCount, int* ints,
                  long intCount) {
  Symbolic s;
  analyse(pattern, order, s);
  return factor(s, values, pivotTolerance, doubles, doubleCount, ints, intCount);
}

void solve(const double* doubles, const int* ints, double* rhs, double* work) {
  const int n = ints[kN];
  if (n == 0) return;
  const Layout lay{n, ints[kNnz], ints[kCapacity]};
  const int* order = ints + lay.order();
  const int* starts = ints + lay.columnStart();
  const int* rows = ints + lay.rowIndex();
  const int* nodes = ints + lay.stepNode();
  const int* partners = ints + lay.stepPartner();
  const double* inverse = doubles + lay.inverse();
  const double* offInverse = doubles + lay.offInverse();
  const double* entries = doubles + lay.entries();
  const int steps = ints[kSteps];
  double* w = work;
  for (int k = 0; k < n; ++k) w[k] = rhs[order[k]];

  auto subtract = [&](int k, int from, double t) {
    for (int a = starts[k] + from; a < starts[k + 1]; ++a) w[rows[a]] -= entries[a] * t;
  };
  auto dot = [&](int k, int from) {
    double sum = 0;
    for (int a = starts[k] + from; a < starts[k + 1]; ++a) sum += entries[a] * w[rows[a]];
    return sum;
  };
  for (int s = 0; s < steps; ++s) {
    const int p = nodes[s], q = partners[s];
    if (q < 0) {
      w[p] *= inverse[p];
      subtract(p, 0, w[p]);
      continue;
    }
    const double u = w[p], v = w[q];
    w[p] = inverse[p] * u + offInverse[p] * v;
    w[q] = offInverse[p] * u + inverse[q] * v;
    subtract(p, 1, w[p]);
    subtract(q, 0, w[q]);
  }

  const int m = ints[kDense];
  const int* denseRow = ints + lay.denseRow();
  double* z = rhs;  // free until the last loop writes the answer back
  for (int k = 0; k < m; ++k) z[k] = w[denseRow[k]];
  bunchKaufmanSolve(doubles + lay.dense(), m, lay.capacity, ints + lay.denseKind(), z);
  for (int k = 0; k < m; ++k) w[denseRow[k]] = z[k];

  for (int s = steps - 1; s >= 0; --s) {
    const int p = nodes[s], q = partners[s];
    if (q < 0) {
      w[p] -= inverse[p] * dot(p, 0);
      continue;
    }
    const double u = dot(p, 1), v = dot(q, 0);
    w[p] -= inverse[p] * u + offInverse[p] * v;
    w[q] -= offInverse[p] * u + inverse[q] * v;
  }
  for (int k = 0; k < n; ++k) rhs[order[k]] = w[k];
}

}  // namespace pemo::solvers::ldl
