#pragma once

#include <mutex>
#include <string>
#include <vector>

#include <IpIpoptApplication.hpp>

#include "pemo/solvers/solver.hpp"

namespace pemo::solvers::detail {

/// Ipopt options pemo sets for a solve with a dual start (Solver::solve's DualStart): with
/// warm_start_init_point Ipopt takes the multipliers from get_starting_point instead of its own
/// estimate, the bound pushes and fractions say how far x, the slacks and the bound multipliers
/// are moved into the interior, and
/// a small mu_init keeps a monotone barrier from starting on the central path of mu = 0.1.
inline constexpr const char* kWarmStartInitPoint = "warm_start_init_point";
inline constexpr const char* kWarmStartBoundPush = "warm_start_bound_push";
inline constexpr const char* kWarmStartBoundFrac = "warm_start_bound_frac";
inline constexpr const char* kWarmStartSlackBoundPush = "warm_start_slack_bound_push";
inline constexpr const char* kWarmStartSlackBoundFrac = "warm_start_slack_bound_frac";
inline constexpr const char* kWarmStartMultBoundPush = "warm_start_mult_bound_push";
inline constexpr const char* kMuInit = "mu_init";

/// An Ipopt option pemo sets on every solve, with the value it sets.
struct IpoptDefault {
  const char* name;
  const char* value;
};

/// pemo's Ipopt defaults, set on every solve before the user's ipopt.* keys (which win).
/// linear_solver pemo: pemo's own LDLᵀ (solvers/src/ldl) instead of MUMPS, whose per-front
/// overhead dominates on the small KKT systems of pemo's tasks. mumps_pivot_order 0 (AMD)
/// instead of MUMPS's automatic choice (7), for a user who picks mumps: it changes only the
/// elimination order, not the pivoting. ma27_pivtol 1e-12 instead of 1e-8, the threshold of
/// the MA27 slot's pivoting (pemo's LDLᵀ): near a solution the rows of active constraints have
/// pivots of 1e-11 to 1e-10 of their column, and each one refused moves its row and all its
/// ancestors in the elimination tree into the dense block; Ipopt raises the tolerance itself
/// (towards ma27_pivtolmax) when a solve comes out inaccurate. docs/solvers.md gives the
/// measurements behind all three.
inline constexpr IpoptDefault kIpoptDefaults[] = {
    {"linear_solver", "pemo"}, {"mumps_pivot_order", "0"}, {"ma27_pivtol", "1e-12"}};

inline constexpr const char* kLinearSolver = "linear_solver";
inline constexpr const char* kLinearSystemScaling = "linear_system_scaling";

/// Whether a solve with `options` runs pemo's LDLᵀ (ipopt.linear_solver: pemo, or unset).
bool usesPemoLinearSolver(const SolverOptions& options);

/// Throws pemo::InputError for options that cannot go with pemo's LDLᵀ when it is used:
/// linear_system_scaling mc19.
void checkPemoLinearSolverOptions(const SolverOptions& options);

/// Serializes everything that touches Ipopt: with MUMPS (Debian's build) Ipopt keeps global
/// state, so two solves in one process must not overlap.
std::mutex& ipoptMutex();

/// Ipopt's registered options, read once from a throwaway IpoptApplication, with pemo's value as
/// the default of those in kIpoptDefaults.
std::vector<OptionInfo> ipoptOptionList();

/// Throws pemo::InputError unless `name` is a registered Ipopt option and `value` is valid for it.
void checkIpoptOption(const std::string& name, const std::string& value);

/// Sets a checked option on `app` with the type Ipopt registered for it.
void setIpoptOption(Ipopt::IpoptApplication& app, const std::string& name,
                    const std::string& value);

}  // namespace pemo::solvers::detail
