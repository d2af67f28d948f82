// Ipopt 3.11 times every step of an iteration, whatever its options: TimedTask::Start and End
// each read Ipopt::CpuTime and Ipopt::SysTime, i.e. two getrusage calls. On this project's
// virtual machines a getrusage costs microseconds, and those calls took 20 % of an Ipopt solve
// of vertical_torque (perf, docs/benchmarks.md); Ipopt 3.12 added an option to switch the timing
// off. libipopt calls both functions through its PLT, so the definitions below, in a library
// loaded before it, take those calls (a libipopt linked with -Bsymbolic-functions would keep its
// own, which is only slower). They read a vDSO clock, or forward to libipopt's own functions when
// pemo asks for precise clocks.
#include "ipopt_clock.hpp"

#include <dlfcn.h>

#include <atomic>
#include <chrono>

#include <IpUtils.hpp>

namespace pemo::solvers::detail {

namespace {

std::atomic<bool> precise{false};

using Clock = Ipopt::Number (*)();

// libipopt's own function of that (mangled) name: the next definition after this library's.
Clock ipoptsOwn(const char* symbol) {
  return reinterpret_cast<Clock>(dlsym(RTLD_NEXT, symbol));
}

Ipopt::Number monotonicSeconds() {
  return std::chrono::duration<Ipopt::Number>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

void setIpoptPreciseClocks(bool value) {
  precise = value;
}

}  // namespace pemo::solvers::detail

namespace Ipopt {

Number CpuTime() {
  static const pemo::solvers::detail::Clock own =
      pemo::solvers::detail::ipoptsOwn("_ZN5Ipopt7CpuTimeEv");
  if (pemo::solvers::detail::precise && own != nullptr) return own();
  return pemo::solvers::detail::monotonicSeconds();
}

Number SysTime() {
  static const pemo::solvers::detail::Clock own =
      pemo::solvers::detail::ipoptsOwn("_ZN5Ipopt7SysTimeEv");
  if (pemo::solvers::detail::precise && own != nullptr) return own();
  return 0;
}

}  // namespace Ipopt
