#include "pemo/tasks/verification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "peak_search.hpp"

namespace pemo::tasks {
namespace {

constexpr double kLowest = -std::numeric_limits<double>::infinity();

// Whether joint j has a limit of this kind that the samples can be checked against.
bool limited(LimitKind kind, int j, const LimitSet& limits, const SolutionSamples& s) {
  const auto finiteIn = [j](const Eigen::VectorXd& limit) {
    return j < limit.size() && std::isfinite(limit[j]);
  };
  switch (kind) {
    case LimitKind::Position:
      return std::isfinite(limits.lower[j]) && std::isfinite(limits.upper[j]);
    case LimitKind::Acceleration:
      return finiteIn(limits.acceleration);
    case LimitKind::Jerk:
      return finiteIn(limits.jerk) && s.jerk.cols() == s.numPoints();
    default:
      return true;
  }
}

double normalized(const SolutionSamples& s, Eigen::Index m, LimitKind kind, int j,
                  const LimitSet& limits) {
  switch (kind) {
    case LimitKind::Position: {
      const double lo = limits.lower[j], up = limits.upper[j];
      return std::max(s.q(j, m) - up, lo - s.q(j, m)) / std::max(up - lo, 1e-12);
    }
    case LimitKind::Velocity:
      return std::abs(s.qd(j, m)) / limits.velocity[j] - 1.0;
    case LimitKind::Acceleration:
      return std::abs(s.qdd(j, m)) / limits.acceleration[j] - 1.0;
    case LimitKind::Jerk:  // a motion without a third derivative there cannot violate it
      return m < s.jerk.cols() ? std::abs(s.jerk(j, m)) / limits.jerk[j] - 1.0 : kLowest;
    default:
      return std::abs(s.tau(j, m)) / limits.effort[j] - 1.0;
  }
}

}  // namespace

double Verification::worst() const {
  return std::max({0.0, position.value, velocity.value, torque.value, acceleration.value,
                   jerk.value, workspace.value});
}

Violation& Verification::of(LimitKind kind) {
  switch (kind) {
    case LimitKind::Position:
      return position;
    case LimitKind::Velocity:
      return velocity;
    case LimitKind::Acceleration:
      return acceleration;
    case LimitKind::Jerk:
      return jerk;
    case LimitKind::Workspace:
      return workspace;
    default:
      return torque;
  }
}

Verification verify(const SolutionSamples& s, const LimitSet& limits, double tolerance,
                    const MotionAt& at) {
  Verification v;
  const int J = static_cast<int>(s.q.rows());
  const int M = s.numPoints();
  v.gridPoints = M;
  std::vector<detail::Peak> peaks;
  Eigen::VectorXd f(M);
  for (LimitKind kind : {LimitKind::Position, LimitKind::Velocity, LimitKind::Torque,
                         LimitKind::Acceleration, LimitKind::Jerk}) {
    Violation& worst = v.of(kind);
    worst.value = kLowest;
    for (int j = 0; j < J; ++j) {
      if (!limited(kind, j, limits, s)) continue;
      for (int m = 0; m < M; ++m) {
        f[m] = normalized(s, m, kind, j, limits);
        if (f[m] > worst.value) worst = {worst.kind, f[m], s.t[m], j};
      }
      detail::gridPeaks(s.t, f, kind, j, tolerance, kPeakSearchMargin, bool(at), peaks);
    }
  }
  if (at) {
    detail::searchPeaks(
        peaks,
        [&limits](const SolutionSamples& x, Eigen::Index m, const detail::Peak& p) {
          return normalized(x, m, p.kind, p.index, limits);
        },
        at);
    v.peaksSearched = static_cast<int>(peaks.size());
  }
  detail::reportPeaks(
      peaks, s.t[M - 1], tolerance, [&v](LimitKind kind) -> Violation& { return v.of(kind); },
      v.violations);
  for (LimitKind kind : {LimitKind::Position, LimitKind::Velocity, LimitKind::Torque,
                         LimitKind::Acceleration, LimitKind::Jerk})
    if (v.of(kind).joint < 0) v.of(kind).value = 0.0;
  return v;
}

}  // namespace pemo::tasks
