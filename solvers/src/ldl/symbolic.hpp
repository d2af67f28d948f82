#pragma once

#include <vector>

#include "ldl/kkt_ldl.hpp"

namespace pemo::solvers::ldl {

/// The filled graph of a symmetric pattern under an elimination order, in permuted indices:
/// column k of L has its rows (all > k, ascending) in rowIndex[columnStart[k], columnStart[k+1]),
/// and parent[k] (the smallest of them, -1 for a root) is k's parent in the elimination tree.
struct Symbolic {
  static constexpr int kIgnored = -1;
  /// The slot of a diagonal entry, (permuted) row i, and back.
  static int diagonalSlot(int i) { return -2 - i; }
  static int diagonalOf(int slot) { return -2 - slot; }

  std::vector<int> permutedIndex;  ///< original index -> position in the order
  std::vector<int> columnStart;
  std::vector<int> rowIndex;
  std::vector<int> parent;
  /// Where triplet k's value goes: an index into rowIndex (and L's entries), a diagonalSlot, or
  /// kIgnored for a triplet out of range.
  std::vector<int> slot;
  /// Relative indices: for L's entry a (row i of column k, i before the trailing clique), the
  /// slots in column i of the rows of column k after a, at relative[relativeStart[a]...], so
  /// that an update finds them without a search. Empty when they would take more than
  /// kRelativeLimit ints; the factorization then searches.
  std::vector<int> relative;
  std::vector<long> relativeStart;
  static constexpr long kRelativeLimit = 1L << 22;
  int ignored = 0;  ///< triplets out of range

  int nnz() const { return static_cast<int>(rowIndex.size()); }
  /// First column of the trailing clique: every column from it on is full below the diagonal.
  int cliqueStart() const;
};

/// Fills `s` for `pattern` eliminated in `order` (order[k] = original index eliminated k-th).
void analyse(const Triplets& pattern, const int* order, Symbolic& s);

}  // namespace pemo::solvers::ldl
