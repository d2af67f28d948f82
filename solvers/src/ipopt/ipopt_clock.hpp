#pragma once

namespace pemo::solvers::detail {

/// Whether Ipopt's clocks (Ipopt::CpuTime, Ipopt::SysTime) read the process's CPU and system
/// time as Ipopt's own do, or a monotonic clock without a system call (the default). pemo asks
/// for the precise ones when a user can see or act on them: Ipopt's own output
/// (print_level > 0, print_timing_statistics) or its max_cpu_time. Set per solve, under
/// ipoptMutex().
void setIpoptPreciseClocks(bool precise);

}  // namespace pemo::solvers::detail
