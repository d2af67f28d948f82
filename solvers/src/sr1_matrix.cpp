#include "pemo/solvers/sr1_matrix.hpp"

#include <cmath>

namespace pemo::solvers {

Sr1Matrix::Sr1Matrix(int n) : B_(Eigen::MatrixXd::Zero(n, n)), r_(n) {}

bool Sr1Matrix::update(const Eigen::Ref<const Eigen::VectorXd>& s,
                       const Eigen::Ref<const Eigen::VectorXd>& y) {
  if (s.squaredNorm() == 0.0) return false;
  r_ = y;
  r_.noalias() -= B_ * s;
  // A pair B already fits leaves only rounding in r: nothing to learn from it.
  if (!(r_.norm() > 1e-12 * y.norm())) return false;
  const double denominator = r_.dot(s);
  if (!(std::abs(denominator) > 1e-8 * s.norm() * r_.norm())) return false;
  // Entry by entry, so that B stays exactly symmetric.
  const Eigen::Index n = B_.rows();
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j; i < n; ++i) {
      const double v = r_[i] * r_[j] / denominator;
      B_(i, j) += v;
      if (i != j) B_(j, i) += v;
    }
  started_ = true;
  return true;
}

}  // namespace pemo::solvers
