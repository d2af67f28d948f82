#pragma once

namespace pemo::solvers::detail {

/// The value of ipopt.linear_solver that selects pemo's own LDLᵀ (solvers/src/ldl).
inline constexpr const char* kPemoLinearSolver = "pemo";

/// Puts pemo's LDLᵀ into the MA27 slot of Ipopt's linear-solver loader (LSL_setMA27 of
/// HSLLoader.h), so that Ipopt's linear_solver "ma27" runs it; idempotent. Ipopt then needs
/// linear_system_scaling other than "mc19", which would go looking for HSL's MC19.
void installPemoLinearSolver();

}  // namespace pemo::solvers::detail
