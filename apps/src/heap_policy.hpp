#pragma once

namespace pemo::app {

/// Keeps freed heap memory mapped for the process's lifetime (glibc only; a no-op elsewhere or
/// where the user set MALLOC_MMAP_THRESHOLD_ / MALLOC_TRIM_THRESHOLD_). MUMPS, under Ipopt,
/// allocates and frees its factorization workspace (~1 MiB) every iteration; by default glibc
/// serves that with mmap and returns it with munmap, so every iteration paid its page faults
/// again: about a fifth of time_optimal's Ipopt solve (docs/benchmarks.md).
void keepSolverWorkspaceMapped();

}  // namespace pemo::app
