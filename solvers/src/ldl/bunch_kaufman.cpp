#include "ldl/bunch_kaufman.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace pemo::solvers::ldl {

namespace {

// Bunch and Kaufman's constant: it bounds the element growth of either pivot size alike.
const double kAlpha = (1.0 + std::sqrt(17.0)) / 8.0;

void swapSymmetric(double* F, int m, int ld, int r, int s, int* perm) {
  if (r == s) return;
  for (int j = 0; j < m; ++j) std::swap(F[long(r) * ld + j], F[long(s) * ld + j]);
  for (int i = 0; i < m; ++i) std::swap(F[long(i) * ld + r], F[long(i) * ld + s]);
  std::swap(perm[r], perm[s]);
}

}  // namespace

DenseCount bunchKaufman(double* F, int m, int ld, int* kind, int* perm) {
  DenseCount count;
  auto at = [F, ld](int i, int j) -> double& { return F[long(i) * ld + j]; };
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
      double rowmax = 0;
      for (int j = k; j < m; ++j) {
        if (j != imax) rowmax = std::max(rowmax, std::abs(at(imax, j)));
      }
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
      // Column k read as row k (both triangles are kept, and row k is not written until the
      // next pivot): contiguous, so the update vectorizes.
      const double* rowK = &at(k, 0);
      for (int i = k + 1; i < m; ++i) {
        const double f = at(i, k) / d;
        if (f == 0) continue;
        double* rowI = &at(i, 0);
        for (int j = k + 1; j < m; ++j) rowI[j] -= f * rowK[j];
      }
      for (int i = k + 1; i < m; ++i) at(i, k) /= d;
      ++k;
      continue;
    }
    const double a = at(k, k), b = at(k + 1, k), c = at(k + 1, k + 1);
    const double det = a * c - b * b;  // < 0 by the choice of the pivot
    kind[k] = 2;
    kind[k + 1] = 0;
    ++count.twoByTwo;
    count.negative += det < 0 ? 1 : (a < 0 ? 2 : 0);
    const double* rowK = &at(k, 0);
    const double* rowK1 = &at(k + 1, 0);
    for (int i = k + 2; i < m; ++i) {
      const double ci = at(i, k), di = at(i, k + 1);
      const double li = (c * ci - b * di) / det;
      const double mi = (a * di - b * ci) / det;
      if (li == 0 && mi == 0) continue;
      double* rowI = &at(i, 0);
      for (int j = k + 2; j < m; ++j) rowI[j] -= li * rowK[j] + mi * rowK1[j];
    }
    for (int i = k + 2; i < m; ++i) {
      const double ci = at(i, k), di = at(i, k + 1);
      at(i, k) = (c * ci - b * di) / det;
      at(i, k + 1) = (a * di - b * ci) / det;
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
