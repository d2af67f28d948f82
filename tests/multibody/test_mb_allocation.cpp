// The per-sample evaluations must not touch the heap. Eigen allocates with malloc, not with
// operator new, so this binary interposes glibc's malloc family (operator new ends there too)
// and counts calls across the hot evaluations.

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>

#include "mb_random_model.hpp"
#include "pemo/multibody/derivatives.hpp"
#include "pemo/multibody/dynamics.hpp"
#include "pemo/multibody/kinematics.hpp"

namespace {
std::atomic<long> allocations{0};
}

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);

void* malloc(std::size_t size) {
  ++allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  ++allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  ++allocations;
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  ++allocations;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  return memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  *out = memalign(alignment, size);
  return *out ? 0 : 12;  // ENOMEM
}
}

namespace pemo::multibody::test {
namespace {

TEST(MultibodyAllocation, HotCallsDoNotAllocate) {
  std::mt19937 rng(8);
  RandomTreeOptions options;
  options.joints = 7;
  const Model model = randomModel(rng, options);
  Data data(model);
  const std::vector<int> wrenches{0, 3};
  data.requestWrenchDerivatives(wrenches);
  const Eigen::VectorXd q = randomVector(rng, 7, 2), qd = randomVector(rng, 7, 2),
                        qdd = randomVector(rng, 7, 2);
  const long before = allocations.load();
  for (int i = 0; i < 3; ++i) {
    computeTorques(model, data, q, qd, qdd);
    computeInverseDynamics(model, data, q, qd, qdd);
    computeMassMatrix(model, data, q);
    computeNonlinearTerms(model, data, q, qd);
    computeForwardKinematics(model, data, q);
    computeInverseDynamicsDerivatives(model, data, q, qd, qdd, wrenches);
  }
  const long during = allocations.load() - before;
  EXPECT_EQ(during, 0);
  // The counter itself must work, or the zero above proves nothing.
  const long probe = allocations.load();
  Eigen::VectorXd grown(100);
  grown.setZero();
  EXPECT_GT(allocations.load(), probe);
  std::vector<int> pushed;
  pushed.push_back(1);
  EXPECT_GT(allocations.load(), probe + 1);
}

}  // namespace
}  // namespace pemo::multibody::test
