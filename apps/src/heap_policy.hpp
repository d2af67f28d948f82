#pragma once

#include <string>

#include "pemo/tasks/task.hpp"

namespace pemo::app {

/// Keeps freed heap memory mapped for the process's lifetime (glibc only; a no-op elsewhere or
/// where the user set MALLOC_MMAP_THRESHOLD_ / MALLOC_TRIM_THRESHOLD_). MUMPS, under Ipopt,
/// allocates and frees its factorization workspace (~1 MiB) every iteration; by default glibc
/// serves that with mmap and returns it with munmap, so every iteration paid its page faults
/// again: about a fifth of time_optimal's Ipopt solve (docs/benchmarks.md).
void keepSolverWorkspaceMapped();

/// The largest structure a solve of `task` builds, estimated from its sizes before anything is
/// allocated: slsqp's dense constraint Jacobian (rows x variables doubles), or the sparse
/// Jacobian with its structure (Ipopt), or the dense output grid, whichever is largest.
struct SolveFootprint {
  double bytes = 0.0;
  std::string what;  ///< e.g. "slsqp's dense constraint Jacobian (30300 x 48 doubles, 11 MiB)"
};
SolveFootprint estimateSolveFootprint(const tasks::Task& task);

/// Throws a one-line pemo::Error (exit 3) when `footprint` does not fit in what the
/// address-space limit (RLIMIT_AS, `ulimit -v`) leaves; no limit, no check.
void checkFitsAddressSpace(const SolveFootprint& footprint);

}  // namespace pemo::app
