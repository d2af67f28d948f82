#include "regularized_nnls.hpp"

#include <algorithm>

#include <Eigen/Cholesky>

namespace pemo::solvers::detail {

namespace {

// The fit is solved through its dual, in the n residual components instead of the k ≥ n
// coefficients: with s = Sᵀw, y(w) = s / μ² (free) or max(s, 0) / μ² (signed), w maximizes the
// strictly concave, piecewise quadratic φ(w) = bᵀw - |w|² / 2 - μ² |y(w)|² / 2, and at its
// maximum w = b - S y, the residual. Newton's step on one piece of φ is exact there.
struct Dual {
  const Eigen::MatrixXd& S;
  const Eigen::VectorXd& b;
  const std::vector<char>& free;
  double mu2;

  void coefficients(const Eigen::VectorXd& w, Eigen::VectorXd& y) const {
    y.noalias() = S.transpose() * w;
    for (Eigen::Index c = 0; c < y.size(); ++c)
      y[c] = (free[static_cast<std::size_t>(c)] != 0 ? y[c] : std::max(y[c], 0.0)) / mu2;
  }
  double value(const Eigen::VectorXd& w, const Eigen::VectorXd& y) const {
    return b.dot(w) - 0.5 * w.squaredNorm() - 0.5 * mu2 * y.squaredNorm();
  }
  // The columns on the piece of φ that w lies on: free ones, and signed ones with s > 0.
  void piece(const Eigen::VectorXd& w, std::vector<char>& on) const {
    const Eigen::VectorXd s = S.transpose() * w;
    for (Eigen::Index c = 0; c < s.size(); ++c)
      on[static_cast<std::size_t>(c)] = free[static_cast<std::size_t>(c)] != 0 || s[c] > 0.0;
  }
};

}  // namespace

Eigen::VectorXd regularizedSignConstrainedLeastSquares(const Eigen::MatrixXd& A,
                                                       const Eigen::VectorXd& b,
                                                       const std::vector<char>& free, double mu) {
  const Eigen::Index n = A.rows();
  const Eigen::Index k = A.cols();
  if (k == 0 || n == 0) return Eigen::VectorXd::Zero(k);
  const Eigen::VectorXd norms = A.colwise().norm().transpose();
  Eigen::MatrixXd S = A;
  for (Eigen::Index c = 0; c < k; ++c)
    if (norms[c] > 0.0) S.col(c) /= norms[c];
  const Dual dual{S, b, free, mu * mu};

  Eigen::VectorXd w = Eigen::VectorXd::Zero(n), y(k), trialY(k), g(n), d(n), trial(n);
  std::vector<char> on(static_cast<std::size_t>(k)), next(on.size());
  Eigen::MatrixXd columns(n, k), M(n, n);
  dual.coefficients(w, y);
  double value = dual.value(w, y);
  dual.piece(w, on);
  // Each full step ends on the maximum of a piece; there are finitely many pieces and φ rises.
  const int maxIterations = 2 * static_cast<int>(k) + 20;
  for (int iteration = 0; iteration < maxIterations; ++iteration) {
    g = b - w - S * y;
    Eigen::Index p = 0;
    for (Eigen::Index c = 0; c < k; ++c)
      if (on[static_cast<std::size_t>(c)] != 0) columns.col(p++) = S.col(c);
    M.setIdentity();
    if (p > 0) M.selfadjointView<Eigen::Lower>().rankUpdate(columns.leftCols(p), 1.0 / dual.mu2);
    d = M.selfadjointView<Eigen::Lower>().llt().solve(g);
    const double slope = g.dot(d);
    if (!(slope > 0.0)) break;
    double t = 1.0, trialValue = value;
    for (; t > 1e-12; t *= 0.5) {
      trial = w + t * d;
      dual.coefficients(trial, trialY);
      trialValue = dual.value(trial, trialY);
      if (trialValue >= value + 1e-4 * t * slope) break;
    }
    if (!(trialValue > value)) break;  // roundoff: no ascent left
    w = trial;
    y = trialY;
    value = trialValue;
    dual.piece(w, next);
    const bool samePiece = next == on;
    on.swap(next);
    // A column at s = 0 to rounding can flip pieces back and forth by steps of roundoff size.
    const bool stalled =
        t * d.lpNorm<Eigen::Infinity>() <= 1e-15 * std::max(1.0, w.lpNorm<Eigen::Infinity>());
    if ((t == 1.0 && samePiece) || stalled) break;
  }
  for (Eigen::Index c = 0; c < k; ++c) y[c] = norms[c] > 0.0 ? y[c] / norms[c] : 0.0;
  return y;
}

}  // namespace pemo::solvers::detail
