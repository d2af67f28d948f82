#include "nnls.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include <Eigen/QR>

#include "column_qr.hpp"

namespace pemo::solvers::detail {

Eigen::VectorXd signConstrainedLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                            const std::vector<char>& free) {
  const Eigen::Index n = A.rows();
  const Eigen::Index k = A.cols();
  Eigen::VectorXd norms = A.colwise().norm().transpose();
  Eigen::MatrixXd scaled = A;
  std::vector<char> usable(static_cast<std::size_t>(k));
  for (Eigen::Index c = 0; c < k; ++c) {
    usable[static_cast<std::size_t>(c)] = norms[c] > 0.0;
    if (norms[c] > 0.0) scaled.col(c) /= norms[c];
  }
  auto isFree = [&](Eigen::Index c) { return free[static_cast<std::size_t>(c)] != 0; };
  auto isUsable = [&](Eigen::Index c) { return usable[static_cast<std::size_t>(c)] != 0; };

  std::vector<char> passive(static_cast<std::size_t>(k), 0);
  std::vector<Eigen::Index> freeColumns;
  for (Eigen::Index c = 0; c < k; ++c)
    if (isFree(c) && isUsable(c)) {
      passive[static_cast<std::size_t>(c)] = 1;
      freeColumns.push_back(c);
    }
  // The free columns may be dependent (rows that coincide; every column when the signs are let
  // free). The factorization holds a basis of them, the leading pivots of a column-pivoted QR;
  // their minimum-norm split is made once, at the end. A signed column enters only when the
  // residual, orthogonal to the columns held, has a component along it: it lies outside their
  // span, so the columns held stay independent and the signed coefficients are unique.
  Eigen::MatrixXd freeMatrix(n, static_cast<Eigen::Index>(freeColumns.size()));
  for (std::size_t i = 0; i < freeColumns.size(); ++i)
    freeMatrix.col(static_cast<Eigen::Index>(i)) = scaled.col(freeColumns[i]);
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> freeSplit;
  if (!freeColumns.empty()) freeSplit.compute(freeMatrix);
  // Eigen's rank threshold for unit columns: a shorter part outside the span is roundoff.
  const double dependent =
      std::numeric_limits<double>::epsilon() * static_cast<double>(std::max<Eigen::Index>(n, 1));
  ColumnQr qr;
  qr.reset(b);
  std::vector<Eigen::Index> held;  // the column at each position of qr
  held.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; !freeColumns.empty() && i < freeSplit.rank(); ++i) {
    const Eigen::Index c =
        freeColumns[static_cast<std::size_t>(freeSplit.colsPermutation().indices()[i])];
    if (qr.append(scaled.col(c), dependent)) held.push_back(c);
  }

  Eigen::VectorXd coefficients(n), trial = Eigen::VectorXd::Zero(k);
  // trial: the least-squares coefficients of the columns held (zero elsewhere).
  auto solveHeld = [&] {
    auto head = coefficients.head(qr.size());
    qr.solve(head);
    for (std::size_t i = 0; i < held.size(); ++i)
      trial[held[i]] = head[static_cast<Eigen::Index>(i)];
  };
  solveHeld();
  Eigen::VectorXd y = trial;
  // Adding a column whose correlation with the residual is below this cannot lower the
  // residual by more than roundoff; it also stops the cycling dependent columns could cause.
  const double threshold = 1e-13 * std::max(1.0, b.norm());
  const int maxIterations = 3 * static_cast<int>(k) + 10;
  Eigen::VectorXd residual(n), w(k);
  for (int iteration = 0; iteration < maxIterations; ++iteration) {
    residual = b;
    for (const Eigen::Index c : held) residual -= y[c] * scaled.col(c);
    w.noalias() = scaled.transpose() * residual;
    Eigen::Index entering = -1;
    for (Eigen::Index c = 0; c < k; ++c)
      if (!passive[static_cast<std::size_t>(c)] && isUsable(c) && w[c] > threshold &&
          (entering < 0 || w[c] > w[entering]))
        entering = c;
    if (entering < 0) break;
    // Outside the span by the argument above, but roundoff can put it inside: it stays out.
    if (!qr.append(scaled.col(entering), dependent)) {
      usable[static_cast<std::size_t>(entering)] = 0;
      continue;
    }
    passive[static_cast<std::size_t>(entering)] = 1;
    held.push_back(entering);
    for (int inner = 0; inner < maxIterations; ++inner) {
      solveHeld();
      double step = 1.0;
      Eigen::Index blocking = -1;
      for (const Eigen::Index c : held)
        if (!isFree(c) && trial[c] <= 0.0 && y[c] / (y[c] - trial[c]) < step) {
          step = y[c] / (y[c] - trial[c]);
          blocking = c;
        }
      y += step * (trial - y);
      if (blocking < 0) break;
      // The blocking column leaves exactly (roundoff could keep it a hair above zero).
      y[blocking] = 0.0;
      for (std::size_t i = held.size(); i-- > 0;) {
        const Eigen::Index c = held[i];
        if (isFree(c) || y[c] > 0.0) continue;
        passive[static_cast<std::size_t>(c)] = 0;
        y[c] = trial[c] = 0.0;
        qr.remove(static_cast<int>(i));
        held.erase(held.begin() + static_cast<std::ptrdiff_t>(i));
      }
    }
  }
  // The signed coefficients are unique; of the free ones that fit the rest of b, the shortest.
  if (!freeColumns.empty()) {
    residual = b;
    for (const Eigen::Index c : held)
      if (!isFree(c)) residual -= y[c] * scaled.col(c);
    const Eigen::VectorXd split = freeSplit.solve(residual);
    for (std::size_t i = 0; i < freeColumns.size(); ++i)
      y[freeColumns[i]] = split[static_cast<Eigen::Index>(i)];
  }
  for (Eigen::Index c = 0; c < k; ++c) y[c] = isUsable(c) ? y[c] / norms[c] : 0.0;
  return y;
}

}  // namespace pemo::solvers::detail
