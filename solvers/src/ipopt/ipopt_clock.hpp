#pragma once

namespace pemo::solvers::detail {

/// Whether Ipopt's clocks (Ipopt::CpuTime, Ipopt::SysTime) must read the process's CPU and
/// system time, as Ipopt's own do: when a user can see or act on them, i.e. Ipopt's own output
/// (print_level > 0, print_timing_statistics) or its max_cpu_time. Set per solve, under
/// ipoptMutex(). Only a program that links the opt-in replacement of those clocks
/// (solvers/ipopt_clock/, target pemo_ipopt_clock; the pemo executable does) reads it; without
/// it Ipopt's own clocks run and are always precise.
void setIpoptPreciseClocks(bool precise);
bool ipoptPreciseClocks();

}  // namespace pemo::solvers::detail
