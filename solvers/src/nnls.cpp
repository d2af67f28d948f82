#include "nnls.hpp"

#include <algorithm>
#include <vector>

#include <Eigen/QR>

namespace pemo::solvers::detail {

namespace {

// The least-squares coefficients of the passive columns (zero elsewhere).
Eigen::VectorXd passiveSolution(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                const std::vector<char>& passive) {
  std::vector<Eigen::Index> columns;
  for (Eigen::Index k = 0; k < A.cols(); ++k)
    if (passive[static_cast<std::size_t>(k)]) columns.push_back(k);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(A.cols());
  if (columns.empty()) return y;
  Eigen::MatrixXd Ap(A.rows(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t c = 0; c < columns.size(); ++c)
    Ap.col(static_cast<Eigen::Index>(c)) = A.col(columns[c]);
  const Eigen::VectorXd yp = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(Ap).solve(b);
  for (std::size_t c = 0; c < columns.size(); ++c) y[columns[c]] = yp[static_cast<Eigen::Index>(c)];
  return y;
}

}  // namespace

Eigen::VectorXd signConstrainedLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                            const std::vector<char>& free) {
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
  for (Eigen::Index c = 0; c < k; ++c)
    passive[static_cast<std::size_t>(c)] = isFree(c) && isUsable(c);
  Eigen::VectorXd y = passiveSolution(scaled, b, passive);
  // Adding a column whose correlation with the residual is below this cannot lower the
  // residual by more than roundoff; it also stops the cycling dependent columns could cause.
  const double threshold = 1e-13 * std::max(1.0, b.norm());
  const int maxIterations = 3 * static_cast<int>(k) + 10;
  for (int iteration = 0; iteration < maxIterations; ++iteration) {
    const Eigen::VectorXd w = scaled.transpose() * (b - scaled * y);
    Eigen::Index entering = -1;
    for (Eigen::Index c = 0; c < k; ++c)
      if (!passive[static_cast<std::size_t>(c)] && isUsable(c) && w[c] > threshold &&
          (entering < 0 || w[c] > w[entering]))
        entering = c;
    if (entering < 0) break;
    passive[static_cast<std::size_t>(entering)] = 1;
    for (int inner = 0; inner < maxIterations; ++inner) {
      const Eigen::VectorXd trial = passiveSolution(scaled, b, passive);
      double step = 1.0;
      Eigen::Index blocking = -1;
      for (Eigen::Index c = 0; c < k; ++c)
        if (passive[static_cast<std::size_t>(c)] && !isFree(c) && trial[c] <= 0.0 &&
            y[c] / (y[c] - trial[c]) < step) {
          step = y[c] / (y[c] - trial[c]);
          blocking = c;
        }
      y += step * (trial - y);
      if (blocking < 0) break;
      // The blocking column leaves exactly (roundoff could keep it a hair above zero).
      y[blocking] = 0.0;
      for (Eigen::Index c = 0; c < k; ++c)
        if (passive[static_cast<std::size_t>(c)] && !isFree(c) && y[c] <= 0.0) {
          passive[static_cast<std::size_t>(c)] = 0;
          y[c] = 0.0;
        }
    }
  }
  for (Eigen::Index c = 0; c < k; ++c) y[c] = isUsable(c) ? y[c] / norms[c] : 0.0;
  return y;
}

}  // namespace pemo::solvers::detail
