#include "nnls_reference.hpp"

#include <algorithm>
#include <random>

#include <Eigen/QR>

namespace pemo::solvers::test {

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

Eigen::VectorXd referenceSignConstrainedLeastSquares(const Eigen::MatrixXd& A,
                                                     const Eigen::VectorXd& b,
                                                     const std::vector<char>& free) {
  const Eigen::Index k = A.cols();
  const Eigen::VectorXd norms = A.colwise().norm().transpose();
  Eigen::MatrixXd scaled = A;
  for (Eigen::Index c = 0; c < k; ++c)
    if (norms[c] > 0.0) scaled.col(c) /= norms[c];
  auto at = [](const std::vector<char>& flags, Eigen::Index c) {
    return flags[static_cast<std::size_t>(c)] != 0;
  };
  std::vector<char> passive(static_cast<std::size_t>(k), 0);
  for (Eigen::Index c = 0; c < k; ++c)
    passive[static_cast<std::size_t>(c)] = at(free, c) && norms[c] > 0;
  Eigen::VectorXd y = passiveSolution(scaled, b, passive);
  const double threshold = 1e-13 * std::max(1.0, b.norm());
  const int maxIterations = 3 * static_cast<int>(k) + 10;
  for (int iteration = 0; iteration < maxIterations; ++iteration) {
    const Eigen::VectorXd w = scaled.transpose() * (b - scaled * y);
    Eigen::Index entering = -1;
    for (Eigen::Index c = 0; c < k; ++c)
      if (!at(passive, c) && norms[c] > 0 && w[c] > threshold &&
          (entering < 0 || w[c] > w[entering]))
        entering = c;
    if (entering < 0) break;
    passive[static_cast<std::size_t>(entering)] = 1;
    for (int inner = 0; inner < maxIterations; ++inner) {
      const Eigen::VectorXd trial = passiveSolution(scaled, b, passive);
      double step = 1.0;
      Eigen::Index blocking = -1;
      for (Eigen::Index c = 0; c < k; ++c)
        if (at(passive, c) && !at(free, c) && trial[c] <= 0.0 && y[c] / (y[c] - trial[c]) < step) {
          step = y[c] / (y[c] - trial[c]);
          blocking = c;
        }
      y += step * (trial - y);
      if (blocking < 0) break;
      y[blocking] = 0.0;
      for (Eigen::Index c = 0; c < k; ++c)
        if (at(passive, c) && !at(free, c) && y[c] <= 0.0) {
          passive[static_cast<std::size_t>(c)] = 0;
          y[c] = 0.0;
        }
    }
  }
  for (Eigen::Index c = 0; c < k; ++c) y[c] = norms[c] > 0 ? y[c] / norms[c] : 0.0;
  return y;
}

CertificateShape certificateShape(int n, int rows, int support, int bounds, int freeRows,
                                  unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  std::uniform_int_distribution<int> first(0, n - 1 - support);
  std::uniform_int_distribution<int> variable(0, n - 2);
  CertificateShape s;
  const int k = rows + bounds;
  s.A = Eigen::MatrixXd::Zero(n, k);
  for (int r = 0; r < rows; ++r) {
    const int from = first(random);
    for (int i = from; i < from + support; ++i) s.A(i, r) = normal(random);
    s.A(n - 1, r) = normal(random);
  }
  for (int c = rows; c < k; ++c) s.A(variable(random), c) = normal(random) < 0 ? -1.0 : 1.0;
  s.free.assign(static_cast<std::size_t>(k), 0);
  for (int r = 0; r < freeRows && r < rows; ++r) s.free[static_cast<std::size_t>(r)] = 1;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(k);
  for (int c = 0; c < k; ++c)
    if (c % 2 == 0) y[c] = std::abs(normal(random));
  s.b = s.A * y;
  for (int i = 0; i < n; ++i) s.b[i] += 0.1 * normal(random);
  return s;
}

}  // namespace pemo::solvers::test
