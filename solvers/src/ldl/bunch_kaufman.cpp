#include "ldl/bunch_kaufman.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace pemo::solvers::ldl {

namespace {

// Bunch and Kaufman's constant: it bounds the element growth of either pivot size alike.
const double kAlpha = (1.0 + std::sqrt(17.0)) / 8.0;

// Swaps rows and columns r < s of the symmetric matrix held by its lower triangle: the parts
// of the two rows left of r, of column r and row s between them, the diagonal, and of the two
// columns below s; (s, r) stays.
void swapSymmetric(double* F, int m, int ld, int r, int s, int* perm) {
  if (r == s) return;
  auto at = [F, ld](int i, int j) -> double& { return F[long(i) * ld + j]; };
  for (int j = 0; j < r; ++j) std::swap(at(r, j), at(s, j));
  for (int j = r + 1; j < s; ++j) std::swap(at(j, r), at(s, j));
  std::swap(at(r, r), at(s, s));
  for (int i = s + 1; i < m; ++i) std::swap(at(i, r), at(i, s));
  std::swap(perm[r], perm[s]);
}

}  // namespace

DenseCount bunchKaufman(double* F, int m, int ld, int* kind, int* perm) {
  DenseCount count;
  auto at = [F, ld](int i, int j) -> double& { return F[long(i) * ld + j]; };
  // The pivot columns, copied so that the updates of the rows below read them contiguously.
  std::vector<double> first(static_cast<std::size_t>(m)), second(static_cast<std::size_t>(m));
  int k = 0;
  while (k < m) {
    const double akk = std::abs(at(k, k));
    int imax = k;
    double colmax = 0;
    for (int i = k + 1; i < m; ++i) {
      if (std::abs(at(i, k)) > colmax) {
        colmax = std::abs(at(i, k));
        imax = i;
      }
    }
    if (akk == 0 && colmax == 0) {
      kind[k] = -1;
      ++count.zero;
      ++k;
      continue;
    }
    int size = 1;
    if (akk < kAlpha * colmax) {
      // Row imax of the active part: left of the diagonal in the row, right of it down the column.
      double rowmax = 0;
      for (int j = k; j < imax; ++j) rowmax = std::max(rowmax, std::abs(at(imax, j)));
      for (int i = imax + 1; i < m; ++i) rowmax = std::max(rowmax, std::abs(at(i, imax)));
      if (akk * rowmax >= kAlpha * colmax * colmax) {
        // the 1 x 1 pivot at k is stable after all
      } else if (std::abs(at(imax, imax)) >= kAlpha * rowmax) {
        swapSymmetric(F, m, ld, k, imax, perm);
      } else {
        swapSymmetric(F, m, ld, k + 1, imax, perm);
        size = 2;
      }
    }
    if (size == 1) {
      const double d = at(k, k);
      kind[k] = 1;
      if (d < 0) ++count.negative;
      double* c = first.data();
      for (int i = k + 1; i < m; ++i) c[i] = at(i, k);
      for (int i = k + 1; i < m; ++i) {
        const double f = c[i] / d;
        if (f == 0) continue;
        double* row = &at(i, 0);
        for (int j = k + 1; j <= i; ++j) row[j] -= f * c[j];
      }
      for (int i = k + 1; i < m; ++i) at(i, k) = c[i] / d;
      ++k;
      continue;
    }
    const double a = at(k, k), b = at(k + 1, k), c = at(k + 1, k + 1);
    const double det = a * c - b * b;  // < 0 by the choice of the pivot
    kind[k] = 2;
    kind[k + 1] = 0;
    ++count.twoByTwo;
    count.negative += det < 0 ? 1 : (a < 0 ? 2 : 0);
    double* c0 = first.data();
    double* c1 = second.data();
    for (int i = k + 2; i < m; ++i) {
      c0[i] = at(i, k);
      c1[i] = at(i, k + 1);
    }
    for (int i = k + 2; i < m; ++i) {
      const double li = (c * c0[i] - b * c1[i]) / det;
      const double mi = (a * c1[i] - b * c0[i]) / det;
      if (li == 0 && mi == 0) continue;
      double* row = &at(i, 0);
      for (int j = k + 2; j <= i; ++j) row[j] -= li * c0[j] + mi * c1[j];
    }
    for (int i = k + 2; i < m; ++i) {
      at(i, k) = (c * c0[i] - b * c1[i]) / det;
      at(i, k + 1) = (a * c1[i] - b * c0[i]) / det;
    }
    k += 2;
  }
  return count;
}

void bunchKaufmanSolve(const double* F, int m, int ld, const int* kind, double* x) {
  auto at = [F, ld](int i, int j) { return F[long(i) * ld + j]; };
  for (int k = 0; k < m; ++k) {
    if (kind[k] == 1) {
      for (int i = k + 1; i < m; ++i) x[i] -= at(i, k) * x[k];
    } else if (kind[k] == 2) {
      for (int i = k + 2; i < m; ++i) x[i] -= at(i, k) * x[k] + at(i, k + 1) * x[k + 1];
    }
  }
  for (int k = 0; k < m; ++k) {
    if (kind[k] == 1) {
      x[k] /= at(k, k);
    } else if (kind[k] == 2) {
      const double a = at(k, k), b = at(k + 1, k), c = at(k + 1, k + 1);
      const double det = a * c - b * b;
      const double u = x[k], v = x[k + 1];
      x[k] = (c * u - b * v) / det;
      x[k + 1] = (a * v - b * u) / det;
    } else if (kind[k] == -1) {
      x[k] = 0;
    }
  }
  for (int k = m - 1; k >= 0; --k) {
    if (kind[k] == 1) {
      for (int i = k + 1; i < m; ++i) x[k] -= at(i, k) * x[i];
    } else if (kind[k] == 2) {
      for (int i = k + 2; i < m; ++i) {
        x[k] -= at(i, k) * x[i];
        x[k + 1] -= at(i, k + 1) * x[i];
      }
    }
  }
}

}  // namespace pemo::solvers::ldl
