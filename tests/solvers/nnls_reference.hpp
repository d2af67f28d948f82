#pragma once

#include <vector>

#include <Eigen/Core>

namespace pemo::solvers::test {

/// The sign-constrained least squares of detail::signConstrainedLeastSquares computed the plain
/// way: Lawson and Hanson's method with a complete orthogonal decomposition of the whole
/// passive matrix at every change of the passive set (O(n p²) each). The reference the updated
/// factorization is tested and benchmarked against.
Eigen::VectorXd referenceSignConstrainedLeastSquares(const Eigen::MatrixXd& A,
                                                     const Eigen::VectorXd& b,
                                                     const std::vector<char>& free);

/// A least-squares problem shaped like the certificate's on a trajectory: n variables, `rows`
/// signed columns, each touching `support` consecutive variables and the last one (t_f), one
/// signed ±e_i column per variable in `bounds`, and b = A y* + a residual with y* >= 0 on
/// about half the columns, so that part of them is active at the solution.
struct CertificateShape {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  std::vector<char> free;
};
CertificateShape certificateShape(int n, int rows, int support, int bounds, int freeRows,
                                  unsigned seed);

}  // namespace pemo::solvers::test
