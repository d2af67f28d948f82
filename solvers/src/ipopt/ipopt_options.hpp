#pragma once

#include <mutex>
#include <string>
#include <vector>

#include <IpIpoptApplication.hpp>

#include "pemo/solvers/solver.hpp"

namespace pemo::solvers::detail {

/// Serializes everything that touches Ipopt: with MUMPS (Debian's build) Ipopt keeps global
/// state, so two solves in one process must not overlap.
std::mutex& ipoptMutex();

/// Ipopt's registered options, read once from a throwaway IpoptApplication.
std::vector<OptionInfo> ipoptOptionList();

/// Throws pemo::InputError unless `name` is a registered Ipopt option and `value` is valid for it.
void checkIpoptOption(const std::string& name, const std::string& value);

/// Sets a checked option on `app` with the type Ipopt registered for it.
void setIpoptOption(Ipopt::IpoptApplication& app, const std::string& name,
                    const std::string& value);

}  // namespace pemo::solvers::detail
