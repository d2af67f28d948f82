#include "bench_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "pemo/core/error.hpp"

namespace pemo::app {
namespace {

double quantile(const std::vector<double>& sorted, double p) {
  const double position = p * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const auto above = std::min(below + 1, sorted.size() - 1);
  const double weight = position - static_cast<double>(below);
  return sorted[below] + weight * (sorted[above] - sorted[below]);
}

}  // namespace

Spread spreadOf(std::vector<double> values) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (values.empty()) return {nan, nan, nan, nan, nan};
  std::sort(values.begin(), values.end());
  return {quantile(values, 0.5), values.front(), values.back(), quantile(values, 0.25),
          quantile(values, 0.75)};
}

double PerformanceProfile::fraction(std::size_t solver, double tau) const {
  const auto& r = ratios.at(solver);
  if (r.empty()) return 0.0;
  const auto within = std::count_if(r.begin(), r.end(), [tau](double x) { return x <= tau; });
  return static_cast<double>(within) / static_cast<double>(r.size());
}

std::vector<double> PerformanceProfile::breakpoints() const {
  std::vector<double> taus{1.0};
  for (const auto& row : ratios)
    for (const double x : row)
      if (std::isfinite(x)) taus.push_back(x);
  std::sort(taus.begin(), taus.end());
  taus.erase(std::unique(taus.begin(), taus.end()), taus.end());
  return taus;
}

PerformanceProfile performanceProfile(const std::vector<std::string>& solvers,
                                      const std::vector<std::vector<double>>& costs) {
  const double inf = std::numeric_limits<double>::infinity();
  PerformanceProfile profile;
  profile.solvers = solvers;
  profile.ratios.assign(solvers.size(), std::vector<double>(costs.size(), inf));
  for (std::size_t p = 0; p < costs.size(); ++p) {
    if (costs[p].size() != solvers.size())
      throw InputError("performance profile: problem " + std::to_string(p) + " has " +
                       std::to_string(costs[p].size()) + " costs for " +
                       std::to_string(solvers.size()) + " solvers");
    double best = inf;
    for (const double c : costs[p])
      if (std::isfinite(c) && c >= 0.0) best = std::min(best, c);
    if (!std::isfinite(best)) continue;
    for (std::size_t s = 0; s < solvers.size(); ++s) {
      const double c = costs[p][s];
      if (!std::isfinite(c) || c < 0.0) continue;
      // A zero best cost (an instant solve) makes every other ratio infinite; treat equal
      // zeros as ties.
      profile.ratios[s][p] = best > 0.0 ? c / best : (c == 0.0 ? 1.0 : inf);
    }
  }
  return profile;
}

std::string performanceProfileCsv(const PerformanceProfile& profile) {
  std::string out = "tau";
  for (const auto& s : profile.solvers) out += "," + s;
  out += "\n";
  auto taus = profile.breakpoints();
  taus.push_back(taus.back() * 1.1);
  char buffer[32];
  for (const double tau : taus) {
    std::snprintf(buffer, sizeof buffer, "%.17g", tau);
    out += buffer;
    for (std::size_t s = 0; s < profile.solvers.size(); ++s) {
      std::snprintf(buffer, sizeof buffer, ",%.17g", profile.fraction(s, tau));
      out += buffer;
    }
    out += "\n";
  }
  return out;
}

}  // namespace pemo::app
