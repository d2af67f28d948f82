#pragma once
/// @file kernel_path.hpp
/// Which compiled code path the inverse-dynamics recursion runs on.

namespace pemo::multibody {

/// Code path of computeTorques / computeInverseDynamics / computeNonlinearTerms. Both compute
/// the same recursion from one source; Avx2 keeps each 3-vector in one 256-bit register.
enum class KernelPath {
  Portable,  ///< any x86-64 (SSE2) or other CPU
  Avx2,      ///< x86-64 with AVX2 and FMA, GCC or Clang builds only
};

/// "portable" or "avx2".
const char* toString(KernelPath path);

/// True if @p path is compiled in and this CPU can run it.
bool kernelPathAvailable(KernelPath path);

/// The path a new Data uses: the environment variable PEMO_KERNEL (portable | avx2) if set,
/// else the fastest available one.
/// @throws pemo::InputError if PEMO_KERNEL names an unknown or unavailable path.
KernelPath defaultKernelPath();

}  // namespace pemo::multibody
