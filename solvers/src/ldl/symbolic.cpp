#include "ldl/symbolic.hpp"

#include <algorithm>
#include <functional>
#include <queue>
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

// Off-diagonal neighbours of every index, sorted, without duplicates.
std::vector<std::vector<int>> adjacency(const Triplets& t) {
  std::vector<std::vector<int>> adj(static_cast<std::size_t>(t.n));
  for (int k = 0; k < t.nz; ++k) {
    if (!inRange(t, k)) continue;
    const int r = t.rows[k] - t.base;
    const int c = t.cols[k] - t.base;
    if (r == c) continue;
    adj[r].push_back(c);
    adj[c].push_back(r);
  }
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  return adj;
}

// The sorted union of a and b without `drop1` and `drop2`.
void unite(const std::vector<int>& a, const std::vector<int>& b, int drop1, int drop2,
           std::vector<int>& out) {
  out.clear();
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    int v;
    if (j == b.size() || (i < a.size() && a[i] < b[j])) {
      v = a[i++];
    } else if (i == a.size() || b[j] < a[i]) {
      v = b[j++];
    } else {
      v = a[i++];
      ++j;
    }
    if (v != drop1 && v != drop2) out.push_back(v);
  }
}

// a := (a without `eliminated`) ∪ (clique without `self`), all sorted. A small clique against a
// long list (a multiplier's dozen variables against a variable's hundreds of rows) goes in by
// binary search and insertion, which moves memory instead of merging element by element.
void absorb(std::vector<int>& a, const std::vector<int>& clique, int self, int eliminated,
            std::vector<int>& scratch) {
  if (8 * clique.size() > a.size()) {
    unite(a, clique, self, eliminated, scratch);
    a.swap(scratch);
    return;
  }
  const auto gone = std::lower_bound(a.begin(), a.end(), eliminated);
  if (gone != a.end() && *gone == eliminated) a.erase(gone);
  auto from = a.begin();
  for (const int w : clique) {
    if (w == self) continue;
    from = std::lower_bound(from, a.end(), w);
    if (from == a.end() || *from != w) from = a.insert(from, w);
  }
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

std::vector<int> minimumDegreeOrder(const Triplets& pattern) {
  const int n = pattern.n;
  std::vector<std::vector<int>> adj = adjacency(pattern);
  using Entry = std::pair<int, int>;  // (degree, index): ties go to the lower index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::vector<int> degree(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    degree[v] = static_cast<int>(adj[v].size());
    queue.push({degree[v], v});
  }
  std::vector<char> eliminated(static_cast<std::size_t>(n), 0);
  std::vector<int> order;
  order.reserve(static_cast<std::size_t>(n));
  std::vector<int> merged;
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (eliminated[v] || d != degree[v]) continue;  // a stale entry
    eliminated[v] = 1;
    order.push_back(v);
    // Eliminating v makes its neighbours a clique; the graph only ever holds live indices.
    const std::vector<int> clique = std::move(adj[v]);
    adj[v].clear();
    for (const int u : clique) {
      absorb(adj[u], clique, u, v, merged);
      degree[u] = static_cast<int>(adj[u].size());
      queue.push({degree[u], u});
    }
  }
  return order;
}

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
