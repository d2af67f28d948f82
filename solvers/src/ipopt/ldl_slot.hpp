#pragma once

namespace pemo::solvers::detail {

/// The value of ipopt.linear_solver that selects pemo's own LDLᵀ (solvers/src/ldl).
inline constexpr const char* kPemoLinearSolver = "pemo";

/// Puts pemo's LDLᵀ into the MA27 slot of Ipopt's linear-solver loader (LSL_setMA27 of
/// HSLLoader.h), so that Ipopt's linear_solver "ma27" runs it. Ipopt's loader overwrites the slot
/// whenever it loads libhsl.so, so every solve that uses it calls this first, under
/// ipoptMutex(). Ipopt then needs linear_system_scaling other than "mc19", which would load
/// HSL.
void installPemoLinearSolver();

}  // namespace pemo::solvers::detail
