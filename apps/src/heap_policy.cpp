#include "heap_policy.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "pemo/core/error.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace pemo::app {
namespace {

std::string mebibytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f MiB", bytes / (1 << 20));
  return text;
}

// Bytes of address space this process maps now (/proc/self/statm, first field, in pages).
double mappedBytes() {
  std::ifstream statm("/proc/self/statm");
  double pages = 0.0;
  statm >> pages;
  return pages * static_cast<double>(::sysconf(_SC_PAGESIZE));
}

}  // namespace

void keepSolverWorkspaceMapped() {
#if defined(__GLIBC__)
  if (std::getenv("MALLOC_MMAP_THRESHOLD_") || std::getenv("MALLOC_TRIM_THRESHOLD_")) return;
  // Blocks up to 64 MiB from the heap, and up to 128 MiB of free heap top kept: far above what a
  // solve holds, far below what the machine has.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
#endif
}

SolveFootprint estimateSolveFootprint(const tasks::Task& task) {
  const auto& spec = task.spec;
  const double joints = task.model.nq();
  const double samples = spec.trajectory.samples;
  const double spans = spec.trajectory.degree + 1;
  const double variables = joints * std::max(1, spec.trajectory.controlPoints - 4) + 1;
  const auto& c = spec.constraints;
  const double kinds = (c.torque ? 1 : 0) + (c.velocity ? 1 : 0) + (c.position ? 1 : 0);
  const double rows = samples * joints * kinds +
                      (c.velocityHull ? joints * (spec.trajectory.controlPoints - 1) : 0);
  // Torque rows are dense in the joints, the others touch one joint's p + 1 control points.
  const double nonZeros = samples * joints * spans * (c.torque ? joints : 0) +
                          samples * joints * spans * (kinds - (c.torque ? 1 : 0));
  const double grid = spec.verify.density * (samples - 1) + 1;
  const auto dims = [](double a, double b) {
    return std::to_string(static_cast<long long>(a)) + " x " +
           std::to_string(static_cast<long long>(b));
  };
  SolveFootprint out;
  if (spec.solver == "slsqp") {
    out.bytes = 8.0 * rows * variables;
    out.what = "slsqp's dense constraint Jacobian (" + dims(rows, variables) + " doubles";
  } else {
    out.bytes = 16.0 * nonZeros;  // value and two indices, in the problem and in the backend
    out.what = "the sparse constraint Jacobian (" +
               std::to_string(static_cast<long long>(nonZeros)) + " entries";
  }
  const double gridBytes = 8.0 * grid * (1 + 10 * joints);
  if (gridBytes > out.bytes) {
    out.bytes = gridBytes;
    out.what = "the dense output grid (" + dims(grid, 1 + 10 * joints) + " doubles";
  }
  out.what += ", " + mebibytes(out.bytes) + ")";
  return out;
}

void checkFitsAddressSpace(const SolveFootprint& footprint) {
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return;
  const double left = static_cast<double>(limit.rlim_cur) - mappedBytes();
  if (footprint.bytes <= left) return;
  throw Error(ErrorCategory::Internal,
              "out of memory: " + footprint.what + " does not fit in the " +
                  mebibytes(std::max(0.0, left)) +
                  " the address-space limit (ulimit -v) leaves; nothing was written");
}

}  // namespace pemo::app
