#pragma once
// The recursions are long functions built from many tiny Eigen expressions. At -O3 GCC stops
// inlining some of them (an out-of-line call per 3-vector cross product showed in perf), so
// the hot entry points ask for everything they call to be inlined into them.

#if defined(__GNUC__)
#define PEMO_FLATTEN __attribute__((flatten))
#else
#define PEMO_FLATTEN
#endif
