#include "pemo/tasks/verification.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace pemo::tasks {
namespace {

constexpr double kLowest = -std::numeric_limits<double>::infinity();
// 0.618^40 shrinks a bracket of two grid steps below 1e-8 of a step: the maximum's value is then
// exact to rounding, since the violation is flat there.
constexpr int kGoldenSteps = 40;
const double kGolden = (std::sqrt(5.0) - 1.0) / 2.0;

bool limited(LimitKind kind, int j, const LimitSet& limits) {
  return kind != LimitKind::Position ||
         (std::isfinite(limits.lower[j]) && std::isfinite(limits.upper[j]));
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
    case LimitKind::Torque:
      break;
  }
  return std::abs(s.tau(j, m)) / limits.effort[j] - 1.0;
}

// The largest value of the parabola through three points (t, f), or the middle value when the
// parabola opens upwards.
double parabolaPeak(const std::array<double, 3>& t, const std::array<double, 3>& f) {
  const double h0 = t[1] - t[0], h1 = t[2] - t[1];
  if (h0 <= 0.0 || h1 <= 0.0) return f[1];
  const double d0 = (f[1] - f[0]) / h0, d1 = (f[2] - f[1]) / h1;
  const double curvature = (d1 - d0) / (h0 + h1);  // half the second derivative
  if (curvature >= 0.0) return f[1];
  const double slope = d0 + curvature * h0;  // first derivative at t[1]
  return f[1] - slope * slope / (4.0 * curvature);
}

// One grid maximum being searched: golden section on [a, b] with probes c < d.
struct Peak {
  LimitKind kind;
  int joint;
  double a, b, c, d, fc, fd;
  bool probedC;  // whether this step's probe is c (else d)
  double best, bestT;
};

// Golden-section maximization of every peak's violation in lockstep, so that each step is one
// evaluation of the motion at all peaks' probe times.
void searchPeaks(std::vector<Peak>& peaks, const LimitSet& limits, const MotionAt& at) {
  const auto P = static_cast<Eigen::Index>(peaks.size());
  if (P == 0) return;
  const auto keep = [](Peak& p, double t, double f) {
    if (f > p.best) p.best = f, p.bestT = t;
  };
  Eigen::VectorXd times(2 * P);
  for (Eigen::Index i = 0; i < P; ++i) {
    Peak& p = peaks[static_cast<std::size_t>(i)];
    p.c = p.b - kGolden * (p.b - p.a);
    p.d = p.a + kGolden * (p.b - p.a);
    times[i] = p.c;
    times[P + i] = p.d;
  }
  const SolutionSamples first = at(times);
  for (Eigen::Index i = 0; i < P; ++i) {
    Peak& p = peaks[static_cast<std::size_t>(i)];
    p.fc = normalized(first, i, p.kind, p.joint, limits);
    p.fd = normalized(first, P + i, p.kind, p.joint, limits);
    keep(p, p.c, p.fc);
    keep(p, p.d, p.fd);
  }
  Eigen::VectorXd probe(P);
  for (int step = 0; step < kGoldenSteps; ++step) {
    for (Eigen::Index i = 0; i < P; ++i) {
      Peak& p = peaks[static_cast<std::size_t>(i)];
      if (p.fc > p.fd) {  // the maximum lies in [a, d]
        p.b = p.d, p.d = p.c, p.fd = p.fc;
        p.c = p.b - kGolden * (p.b - p.a);
        p.probedC = true;
        probe[i] = p.c;
      } else {
        p.a = p.c, p.c = p.d, p.fc = p.fd;
        p.d = p.a + kGolden * (p.b - p.a);
        p.probedC = false;
        probe[i] = p.d;
      }
    }
    const SolutionSamples next = at(probe);
    for (Eigen::Index i = 0; i < P; ++i) {
      Peak& p = peaks[static_cast<std::size_t>(i)];
      const double f = normalized(next, i, p.kind, p.joint, limits);
      (p.probedC ? p.fc : p.fd) = f;
      keep(p, probe[i], f);
    }
  }
}

}  // namespace

double Verification::worst() const {
  return std::max({0.0, position.value, velocity.value, torque.value});
}

Verification verify(const SolutionSamples& s, const LimitSet& limits, double tolerance,
                    const MotionAt& at) {
  Verification v;
  v.position = {"position", kLowest, 0.0, -1};
  v.velocity = {"velocity", kLowest, 0.0, -1};
  v.torque = {"torque", kLowest, 0.0, -1};
  const auto worstOf = [&v](LimitKind kind) -> Violation& {
    return kind == LimitKind::Position   ? v.position
           : kind == LimitKind::Velocity ? v.velocity
                                         : v.torque;
  };
  const int J = static_cast<int>(s.q.rows());
  const int M = s.numPoints();
  v.gridPoints = M;
  const double tf = s.t[M - 1];
  std::vector<Peak> peaks;
  Eigen::VectorXd f(M);
  for (LimitKind kind : {LimitKind::Position, LimitKind::Velocity, LimitKind::Torque})
    for (int j = 0; j < J; ++j) {
      if (!limited(kind, j, limits)) continue;
      Violation& worst = worstOf(kind);
      for (int m = 0; m < M; ++m) {
        f[m] = normalized(s, m, kind, j, limits);
        if (f[m] > worst.value) worst = {worst.kind, f[m], s.t[m], j};
      }
      for (int m = 0; m < M; ++m) {
        const int l = std::max(m - 1, 0), r = std::min(m + 1, M - 1);
        if (f[m] < f[l] || f[m] < f[r]) continue;
        const bool interior = l < m && m < r;
        const double rise =
            interior ? parabolaPeak({s.t[l], s.t[m], s.t[r]}, {f[l], f[m], f[r]}) : f[m];
        const bool searched = at && rise > -kPeakSearchMargin;
        if (searched || (interior && f[m] > tolerance))
          peaks.push_back({kind, j, s.t[l], s.t[r], 0.0, 0.0, 0.0, 0.0, false, f[m], s.t[m]});
      }
    }
  if (at) {
    searchPeaks(peaks, limits, at);
    v.peaksSearched = static_cast<int>(peaks.size());
  }
  for (const Peak& p : peaks) {
    Violation& worst = worstOf(p.kind);
    if (p.best > worst.value) worst = {worst.kind, p.best, p.bestT, p.joint};
    const double tau = p.bestT / tf;
    if (p.best > tolerance && tau > 0.0 && tau < 1.0)
      v.violations.push_back({tau, p.kind, p.joint});
  }
  for (Violation* kind : {&v.position, &v.velocity, &v.torque})
    if (kind->joint < 0) kind->value = 0.0;
  return v;
}

}  // namespace pemo::tasks
