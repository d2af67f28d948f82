#pragma once

// Small pieces PointToPointProblem's source files share.

#include <chrono>

#include "pemo/spline/sampled_basis.hpp"

namespace pemo::tasks::detail {

/// Adds the wall time of a scope to a counter: pemo bench reports evaluation time separately.
class ScopedTimer {
 public:
  explicit ScopedTimer(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() {
    total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

/// Value of row `k`, entry `r` of a row-major sampled basis matrix (each row has p + 1 entries).
inline double basisAt(const spline::SampledBasis::Matrix& N, int k, int r) {
  return N.valuePtr()[N.outerIndexPtr()[k] + r];
}

}  // namespace pemo::tasks::detail
