#pragma once

// The evaluation timer of PointToPointProblem.

#include <chrono>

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

}  // namespace pemo::tasks::detail
