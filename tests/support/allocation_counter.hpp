#pragma once

// Counts heap allocations of the whole process. Eigen allocates with malloc, not operator new,
// so allocation_counter.cpp interposes glibc's malloc family (operator new ends there too).
// Link it into a test binary to use it.

namespace pemo::test {

/// Heap allocations (malloc, calloc, realloc, memalign and friends) since the process started.
long heapAllocations();

}  // namespace pemo::test
