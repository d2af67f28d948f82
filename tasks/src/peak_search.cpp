#include "peak_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace pemo::tasks::detail {
namespace {

// 0.618^40 shrinks a bracket of two grid steps below 1e-8 of a step: the maximum's value is then
// exact to rounding, since the violation is flat there.
constexpr int kGoldenSteps = 40;
const double kGolden = (std::sqrt(5.0) - 1.0) / 2.0;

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

void keep(Peak& p, double t, double f) {
  if (f > p.best) p.best = f, p.bestT = t;
}

}  // namespace

void gridPeaks(const Eigen::VectorXd& t, const Eigen::VectorXd& f, LimitKind kind, int index,
               double tolerance, double margin, bool searching, std::vector<Peak>& peaks) {
  const auto M = static_cast<int>(t.size());
  for (int m = 0; m < M; ++m) {
    const int l = std::max(m - 1, 0), r = std::min(m + 1, M - 1);
    if (f[m] < f[l] || f[m] < f[r]) continue;
    const bool interior = l < m && m < r;
    const double rise = interior ? parabolaPeak({t[l], t[m], t[r]}, {f[l], f[m], f[r]}) : f[m];
    const bool searched = searching && rise > -margin;
    if (searched || (interior && f[m] > tolerance))
      peaks.push_back({kind, index, t[l], t[r], 0.0, 0.0, 0.0, 0.0, false, f[m], t[m]});
  }
}

void searchPeaks(std::vector<Peak>& peaks, const PeakValue& value, const MotionAt& at) {
  const auto P = static_cast<Eigen::Index>(peaks.size());
  if (P == 0) return;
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
    p.fc = value(first, i, p);
    p.fd = value(first, P + i, p);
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
      const double f = value(next, i, p);
      (p.probedC ? p.fc : p.fd) = f;
      keep(p, probe[i], f);
    }
  }
}

void reportPeaks(const std::vector<Peak>& peaks, double tf, double tolerance,
                 const std::function<Violation&(LimitKind)>& worstOf,
                 std::vector<GridViolation>& violations) {
  for (const Peak& p : peaks) {
    Violation& worst = worstOf(p.kind);
    if (p.best > worst.value) worst = {worst.kind, p.best, p.bestT, p.index};
    const double tau = p.bestT / tf;
    if (p.best > tolerance && tau > 0.0 && tau < 1.0) violations.push_back({tau, p.kind, p.index});
  }
}

}  // namespace pemo::tasks::detail
