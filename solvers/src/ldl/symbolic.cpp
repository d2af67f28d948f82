#include "ldl/symbolic.hpp"

#include <algorithm>
#include <utility>

namespace pemo::solvers::ldl {

namespace {

bool inRange(const Triplets& t, int k) {
  const int r = t.rows[k] - t.base;
  const int c = t.cols[k] - t.base;
  return r >= 0 && r < t.n && c >= 0 && c < t.n;
}

// Triplet k's row and column (in range) as positions in the order.
std::pair<int, int> permuted(const Triplets& t, const std::vector<int>& permutedIndex, int k) {
  return {permutedIndex[t.rows[k] - t.base], permutedIndex[t.cols[k] - t.base]};
}

void relativeIndices(Symbolic& s) {
  const int n = static_cast<int>(s.parent.size());
  const int clique = s.cliqueStart();
  s.relativeStart.assign(static_cast<std::size_t>(s.nnz()) + 1, 0);
  for (int k = 0; k < n; ++k) {
    for (int a = s.columnStart[k]; a < s.columnStart[k + 1]; ++a) {
      const long after = s.rowIndex[a] < clique ? s.columnStart[k + 1] - a - 1 : 0;
      s.relativeStart[a + 1] = s.relativeStart[a] + after;
    }
  }
  s.relative.clear();
  if (s.relativeStart.back() > Symbolic::kRelativeLimit) return;
  s.relative.resize(static_cast<std::size_t>(s.relativeStart.back()));
  for (int k = 0; k < n; ++k) {
    for (int a = s.columnStart[k]; a < s.columnStart[k + 1]; ++a) {
      const int i = s.rowIndex[a];
      if (i >= clique) continue;
      // Column k's rows after i lie in column i's pattern, in the same ascending order.
      int slot = s.columnStart[i];
      long out = s.relativeStart[a];
      for (int b = a + 1; b < s.columnStart[k + 1]; ++b) {
        while (s.rowIndex[slot] < s.rowIndex[b]) ++slot;
        s.relative[out++] = slot;
      }
    }
  }
}

}  // namespace

int Symbolic::cliqueStart() const {
  const int n = static_cast<int>(parent.size());
  int k = n;
  while (k > 0 && columnStart[k] - columnStart[k - 1] == n - k) --k;
  return k;
}

void analyse(const Triplets& pattern, const int* order, Symbolic& s) {
  const int n = pattern.n;
  s.permutedIndex.assign(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < n; ++k) s.permutedIndex[order[k]] = k;

  // Upper neighbours (later in the order) of every column, in permuted indices.
  std::vector<int> count(static_cast<std::size_t>(n) + 1, 0);
  s.ignored = 0;
  for (int k = 0; k < pattern.nz; ++k) {
    if (!inRange(pattern, k)) {
      ++s.ignored;
      continue;
    }
    const auto [i, j] = permuted(pattern, s.permutedIndex, k);
    if (i != j) ++count[std::min(i, j) + 1];
  }
  for (int k = 0; k < n; ++k) count[k + 1] += count[k];
  std::vector<int> upper(static_cast<std::size_t>(count[n]));
  std::vector<int> fill(count.begin(), count.end() - 1);
  for (int k = 0; k < pattern.nz; ++k) {
    if (!inRange(pattern, k)) continue;
    const auto [i, j] = permuted(pattern, s.permutedIndex, k);
    if (i != j) upper[fill[std::min(i, j)]++] = std::max(i, j);
  }

  // Column k of L: its upper neighbours and its children's columns below k.
  s.columnStart.assign(static_cast<std::size_t>(n) + 1, 0);
  s.rowIndex.clear();
  s.parent.assign(static_cast<std::size_t>(n), -1);
  std::vector<int> firstChild(static_cast<std::size_t>(n), -1);
  std::vector<int> nextSibling(static_cast<std::size_t>(n), -1);
  std::vector<int> mark(static_cast<std::size_t>(n), -1);
  for (int k = 0; k < n; ++k) {
    const std::size_t begin = s.rowIndex.size();
    auto add = [&](int i) {
      if (i > k && mark[i] != k) {
        mark[i] = k;
        s.rowIndex.push_back(i);
      }
    };
    for (int a = count[k]; a < count[k + 1]; ++a) add(upper[a]);
    for (int c = firstChild[k]; c >= 0; c = nextSibling[c]) {
      for (int a = s.columnStart[c]; a < s.columnStart[c + 1]; ++a) add(s.rowIndex[a]);
    }
    std::sort(s.rowIndex.begin() + static_cast<std::ptrdiff_t>(begin), s.rowIndex.end());
    s.columnStart[k + 1] = static_cast<int>(s.rowIndex.size());
    if (s.rowIndex.size() > begin) {
      const int p = s.rowIndex[begin];
      s.parent[k] = p;
      nextSibling[k] = firstChild[p];
      firstChild[p] = k;
    }
  }

  relativeIndices(s);

  s.slot.assign(static_cast<std::size_t>(pattern.nz), Symbolic::kIgnored);
  for (int k = 0; k < pattern.nz; ++k) {
    if (!inRange(pattern, k)) continue;
    const auto [i, j] = permuted(pattern, s.permutedIndex, k);
    if (i == j) {
      s.slot[k] = Symbolic::diagonalSlot(i);
      continue;
    }
    const int lo = std::min(i, j), hi = std::max(i, j);
    const auto first = s.rowIndex.begin() + s.columnStart[lo];
    const auto last = s.rowIndex.begin() + s.columnStart[lo + 1];
    s.slot[k] = static_cast<int>(std::lower_bound(first, last, hi) - s.rowIndex.begin());
  }
}

}  // namespace pemo::solvers::ldl
