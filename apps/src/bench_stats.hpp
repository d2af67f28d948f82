#pragma once

/// @file bench_stats.hpp
/// Statistics of repeated solves: robust spread of wall times and the Dolan-Moré performance
/// profile that compares backends across problems.

#include <string>
#include <vector>

namespace pemo::app {

/// Median, extremes and quartiles (linear interpolation between order statistics). All NaN
/// for no values.
struct Spread {
  double median, min, max, q1, q3;
};

Spread spreadOf(std::vector<double> values);

/// Dolan & Moré (2002): for solver s, rho_s(tau) = share of problems p whose cost t_ps is
/// within tau of the best solver's on p. A failed solve has cost +inf and never counts.
struct PerformanceProfile {
  std::vector<std::string> solvers;
  /// ratios[s][p] = t_ps / min_s' t_s'p (>= 1), +inf if s failed on p or every solver did.
  std::vector<std::vector<double>> ratios;
  /// rho_s(tau) in [0, 1].
  double fraction(std::size_t solver, double tau) const;
  /// Every distinct finite ratio, ascending, starting at 1: where some rho_s steps.
  std::vector<double> breakpoints() const;
};

/// `costs[p][s]`: cost (e.g. median wall time) of solver s on problem p; +inf = failed.
/// @throws pemo::InputError if a row does not have one entry per solver.
PerformanceProfile performanceProfile(const std::vector<std::string>& solvers,
                                      const std::vector<std::vector<double>>& costs);

/// CSV "tau,<solver>..." with one row per breakpoint (plus one row beyond the last, so the
/// steps end visibly) for gnuplot's `with steps`.
std::string performanceProfileCsv(const PerformanceProfile& profile);

}  // namespace pemo::app
