#pragma once

#include <Eigen/Core>

namespace pemo::solvers::detail {

/// A QR factorization A = Q R of a matrix whose columns are appended and deleted one at a time,
/// each change an O(n²) update (a Householder reflection to append, Givens rotations to delete)
/// instead of an O(n p²) refactorization. Q (n×n) is kept explicitly, with Qᵀb for one
/// right-hand side b, so the least-squares coefficients of the current columns are one
/// triangular solve. Storage is reserved by reset(); the updates do not allocate.
class ColumnQr {
 public:
  /// Empties the factorization for columns of b.size() rows and the right-hand side b.
  void reset(const Eigen::VectorXd& b);

  /// The number of columns held.
  int size() const { return p_; }

  /// Appends column a (a.size() == rows) unless the part of a orthogonal to the columns held is
  /// no longer than `dependent`: then a lies numerically in their span, nothing changes and
  /// the answer is false.
  bool append(const Eigen::Ref<const Eigen::VectorXd>& a, double dependent);

  /// Deletes the column at position j (0 <= j < size()); the later ones move up by one.
  void remove(int j);

  /// The least-squares coefficients y of the columns held for b (y.size() == size()).
  void solve(Eigen::Ref<Eigen::VectorXd> y) const;

 private:
  Eigen::MatrixXd q_, r_;
  Eigen::VectorXd qtb_, v_, workspace_;
  int p_ = 0;
};

}  // namespace pemo::solvers::detail
