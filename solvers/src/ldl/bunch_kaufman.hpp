#pragma once

namespace pemo::solvers::ldl {

/// Inertia and rank of a dense factorization.
struct DenseCount {
  int negative = 0;
  int zero = 0;
  int twoByTwo = 0;
};

/// Bunch-Kaufman factorization P F Pᵀ = L D Lᵀ of the symmetric m x m matrix F (row-major with
/// leading dimension ld, held by its lower triangle; the upper one is neither read nor
/// written), in place: L below the diagonal, D's 1 x 1 pivots
/// on it, a 2 x 2 pivot at (k, k + 1) as F[k][k], F[k+1][k], F[k+1][k+1]. kind[k] is 1 for a
/// 1 x 1 pivot, 2 and 0 for the first and second row of a 2 x 2 one, -1 for a zero pivot (a
/// column that is exactly zero); perm[k] is the row of F that ended up at k, and starts as the
/// caller's labels of the rows.
DenseCount bunchKaufman(double* F, int m, int ld, int* kind, int* perm);

/// x := F⁻¹ x with F factored by bunchKaufman; x is in factored (permuted) order, and the
/// components of zero pivots are set to 0.
void bunchKaufmanSolve(const double* F, int m, int ld, const int* kind, double* x);

}  // namespace pemo::solvers::ldl
