// An opt-in replacement of Ipopt's clocks, linked into a program by target pemo_ipopt_clock
// (the pemo executable links it; libpemo_solvers does not, so no other program gets it).
//
// Ipopt 3.11 times every step of an iteration, whatever its options: TimedTask::Start and End
// each read Ipopt::CpuTime and Ipopt::SysTime, i.e. two getrusage system calls; Ipopt 3.12 added
// an option to switch the timing off. On small KKT systems those calls are a sizeable part of a
// solve (docs/solvers.md, "Ipopt's clocks", has the measurement). libipopt calls both functions
// through its PLT, so definitions in the executable take those calls (a libipopt linked with
// -Bsymbolic-functions would keep its own, which is only slower). They read a vDSO clock, or
// forward to libipopt's own functions when pemo asks for precise clocks.
#include <dlfcn.h>

#include <chrono>

#include <IpUtils.hpp>

#include "ipopt/ipopt_clock.hpp"

namespace {

using Clock = Ipopt::Number (*)();

// libipopt's own function of that (mangled) name: the next definition after this program's.
Clock ipoptsOwn(const char* symbol) {
  return reinterpret_cast<Clock>(dlsym(RTLD_NEXT, symbol));
}

Ipopt::Number monotonicSeconds() {
  return std::chrono::duration<Ipopt::Number>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

namespace Ipopt {

Number CpuTime() {
  static const Clock own = ipoptsOwn("_ZN5Ipopt7CpuTimeEv");
  if (pemo::solvers::detail::ipoptPreciseClocks() && own != nullptr) return own();
  return monotonicSeconds();
}

Number SysTime() {
  static const Clock own = ipoptsOwn("_ZN5Ipopt7SysTimeEv");
  if (pemo::solvers::detail::ipoptPreciseClocks() && own != nullptr) return own();
  return 0;
}

}  // namespace Ipopt
