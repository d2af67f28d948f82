#pragma once

#include <vector>

#include "ldl/kkt_ldl.hpp"

namespace pemo::solvers::ldl {

/// The filled graph of a symmetric pattern under an elimination order, in permuted indices:
/// column k of L has its rows (all > k, ascending) in rowIndex[columnStart[k], columnStart[k+1]),
/// and parent[k] (the smallest of them, -1 for a root) is k's parent in the elimination tree.
struct Symbolic {
  std::vector<int> permutedIndex;  ///< original index -> position in the order
  std::vector<int> columnStart;
  std::vector<int> rowIndex;
  std::vector<int> parent;
  int ignored = 0;  ///< triplets out of range

  int nnz() const { return static_cast<int>(rowIndex.size()); }
  /// First column of the trailing clique: every column from it on is full below the diagonal.
  int cliqueStart() const;
};

/// Fills `s` for `pattern` eliminated in `order` (order[k] = original index eliminated k-th).
void analyse(const Triplets& pattern, const int* order, Symbolic& s);

}  // namespace pemo::solvers::ldl
