#include "pemo/multibody/kernel_path.hpp"

#include <pemo/core/error.hpp>

#include <cstdlib>
#include <string>

#include "kernel_config.hpp"

namespace pemo::multibody {

const char* toString(KernelPath path) {
  return path == KernelPath::Avx2 ? "avx2" : "portable";
}

bool kernelPathAvailable(KernelPath path) {
  if (path == KernelPath::Portable) return true;
#if PEMO_HAVE_AVX2_PATH
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

KernelPath defaultKernelPath() {
  const char* env = std::getenv("PEMO_KERNEL");
  if (env == nullptr || *env == '\0') {
    return kernelPathAvailable(KernelPath::Avx2) ? KernelPath::Avx2 : KernelPath::Portable;
  }
  const std::string name(env);
  for (KernelPath path : {KernelPath::Portable, KernelPath::Avx2}) {
    if (name != toString(path)) continue;
    if (!kernelPathAvailable(path)) {
      throw InputError("PEMO_KERNEL=" + name + ": this build or CPU cannot run that path");
    }
    return path;
  }
  throw InputError("PEMO_KERNEL=" + name + ": unknown kernel path (portable, avx2)");
}

}  // namespace pemo::multibody
