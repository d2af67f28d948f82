// The elimination order of pemo's LDLᵀ from SuiteSparse's AMD: approximate minimum degree on
// the quotient graph, whose work grows with the nonzeros of the pattern rather than with the
// fill an explicit elimination graph holds (docs/solvers.md, "pemo's linear solver").
#include <suitesparse/amd.h>

#include <algorithm>
#include <new>
#include <stdexcept>
#include <vector>

#include "ldl/kkt_ldl.hpp"

namespace pemo::solvers::ldl {

namespace {

// The strictly lower pattern of the matrix (entries of either triangle folded below the
// diagonal) by columns, rows ascending and without duplicates: AMD's fast path, which orders
// the pattern of A + Aᵀ without copying it.
void lowerColumns(const Triplets& t, std::vector<int>& start, std::vector<int>& rows) {
  const int n = t.n;
  auto entry = [&t, n](int k, int& row, int& col) {
    const int r = t.rows[k] - t.base;
    const int c = t.cols[k] - t.base;
    if (r < 0 || r >= n || c < 0 || c >= n || r == c) return false;
    row = std::max(r, c);
    col = std::min(r, c);
    return true;
  };
  start.assign(static_cast<std::size_t>(n) + 1, 0);
  int row = 0, col = 0;
  for (int k = 0; k < t.nz; ++k) {
    if (entry(k, row, col)) ++start[col + 1];
  }
  for (int j = 0; j < n; ++j) start[j + 1] += start[j];
  rows.resize(static_cast<std::size_t>(start[n]));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int k = 0; k < t.nz; ++k) {
    if (entry(k, row, col)) rows[fill[col]++] = row;
  }
  int out = 0;
  for (int j = 0; j < n; ++j) {
    const auto begin = rows.begin() + start[j];
    const auto end = rows.begin() + start[j + 1];
    std::sort(begin, end);
    const int kept = static_cast<int>(std::unique(begin, end) - begin);
    if (out != start[j]) std::copy(begin, begin + kept, rows.begin() + out);
    start[j] = out;
    out += kept;
  }
  start[n] = out;
  rows.resize(static_cast<std::size_t>(out));
}

}  // namespace

std::vector<int> amdOrder(const Triplets& pattern) {
  std::vector<int> start, rows;
  lowerColumns(pattern, start, rows);
  std::vector<int> order(static_cast<std::size_t>(pattern.n));
  // AMD refuses null arrays, which empty vectors may give (a diagonal pattern, n = 0).
  rows.reserve(1);
  order.reserve(1);
  double control[AMD_CONTROL];
  double info[AMD_INFO];
  amd_defaults(control);
  const int status = amd_order(pattern.n, start.data(), rows.data(), order.data(), control, info);
  if (status == AMD_OUT_OF_MEMORY) throw std::bad_alloc();
  if (status != AMD_OK) throw std::logic_error("amd_order refused a pattern pemo built itself");
  // Leaves first (an Ipopt KKT system's slacks, each coupled to its multiplier only): taking a
  // leaf fills nothing, while a leaf taken after its neighbour would fill with that neighbour's
  // clique, and a multiplier taken before its slack has a zero pivot that the factorization must
  // delay. AMD's approximate degrees do not always see that. The leaves go by degree, then
  // index, so of two leaves coupled only to each other (a variable and the multiplier of a row
  // on it alone) Ipopt's variable, with its nonzero diagonal, comes first; the rest follow in
  // AMD's order. Moving leaves ahead never adds fill.
  std::vector<int> degree(static_cast<std::size_t>(pattern.n), 0);
  for (int j = 0; j < pattern.n; ++j) {
    degree[j] += start[j + 1] - start[j];
    for (int a = start[j]; a < start[j + 1]; ++a) ++degree[rows[a]];
  }
  const auto rest = std::stable_partition(order.begin(), order.end(),
                                          [&degree](int v) { return degree[v] <= 1; });
  std::sort(order.begin(), rest, [&degree](int a, int b) {
    return degree[a] != degree[b] ? degree[a] < degree[b] : a < b;
  });
  return order;
}

}  // namespace pemo::solvers::ldl
