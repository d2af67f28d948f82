#pragma once
// Whether the AVX2 copy of the dynamics recursion is compiled: x86-64 GCC or Clang, which both
// take a per-function target and the vector extensions the AVX2 lanes are written in.

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define PEMO_HAVE_AVX2_PATH 1
#else
#define PEMO_HAVE_AVX2_PATH 0
#endif
