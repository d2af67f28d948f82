#pragma once

#include <vector>

namespace pemo::solvers::ldl {

/// The pattern of a symmetric n x n matrix as triplets: entry k sits at (rows[k], cols[k]) in
/// either triangle, indices counted from `base` (1 for Fortran callers such as Ipopt's MA27
/// interface). Duplicates are summed; entries out of range are ignored (and counted).
struct Triplets {
  int n = 0;
  int nz = 0;
  const int* rows = nullptr;
  const int* cols = nullptr;
  int base = 0;
};

/// An elimination order by SuiteSparse's AMD (approximate minimum degree, default controls),
/// with the leaves of the graph moved first: order[k] is the index (counted from 0) eliminated
/// k-th. On an Ipopt KKT system the slacks (degree 1) come first; multipliers and variables
/// follow in AMD's order. Deterministic; its work grows with the nonzeros of the pattern.
/// @throws std::bad_alloc when AMD runs out of memory.
std::vector<int> amdOrder(const Triplets& pattern);

/// Storage for factor(): doubles and ints. `delayed` is the number of pivots beyond the root
/// clique the dense block may take before factor() asks for more.
struct Sizes {
  long doubles = 0;
  long ints = 0;
};
Sizes factorSizes(const Triplets& pattern, const int* order, int delayed);

struct Symbolic;
/// factorSizes for a pattern already analysed (ldl/symbolic.hpp).
Sizes factorSizes(const Symbolic& symbolic, int delayed);

enum class FactorStatus {
  Ok,
  Singular,         ///< a pivot was exactly zero; `rank` says how many were not
  NeedMoreDoubles,  ///< give at least `required` doubles and factor again
  NeedMoreInts,     ///< give at least `required` ints and factor again
};

struct FactorInfo {
  FactorStatus status = FactorStatus::Ok;
  int negative = 0;  ///< negative eigenvalues of the matrix (its inertia, by Sylvester's law)
  int rank = 0;
  int twoByTwo = 0;  ///< 2 x 2 pivots taken, in the sparse part and in the dense block
  int dense = 0;     ///< order of the dense trailing block (with NeedMore*: the order asked for)
  /// With NeedMore*: room for a dense block twice as large (at least 16 more rows), which may
  /// again not be enough; a caller grows the array and factors until the status is another.
  long required = 0;
};

/// P A Pᵀ = L D Lᵀ with D of 1 x 1 and 2 x 2 blocks, written to `doubles` and `ints` (which
/// solve() reads, and nothing else). Pivots follow `order` with a threshold test (|pivot| >=
/// pivotTolerance x the largest entry of its column, or the 2 x 2 analogue with its parent in
/// the elimination tree); a pivot that fails moves, with its ancestors, to a dense trailing block
/// factored by Bunch-Kaufman. `values[k]` belongs to triplet k. pivotTolerance 0 accepts any
/// nonzero pivot, rounding residue too, as in MA27; the inertia can then be wrong (Ipopt's
/// ma27_pivtol is > 0).
FactorInfo factor(const Triplets& pattern, const double* values, const int* order,
                  double pivotTolerance, double* doubles, long doubleCount, int* ints,
                  long intCount);

/// factor() for a pattern already analysed under its order (ldl/symbolic.hpp): a caller that
/// factors the same pattern many times (Ipopt, every iteration) analyses it once.
FactorInfo factor(const Symbolic& symbolic, const double* values, double pivotTolerance,
                  double* doubles, long doubleCount, int* ints, long intCount);

/// Overwrites rhs (length n) with A⁻¹ rhs from a factorization with status Ok; work holds n
/// doubles.
void solve(const double* doubles, const int* ints, double* rhs, double* work);

}  // namespace pemo::solvers::ldl
