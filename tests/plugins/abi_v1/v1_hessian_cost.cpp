// A cost plugin of ABI 1 with the optional second derivatives appended to the descriptor, the
// layout the SDK wrote before ABI 2 (declared parameters, joint limits in the sample): pemo
// must keep loading it, use its Hessian, and solve with it. L = Σ τ_i², ∂²L/∂τ² = 2 I.
#include "v1_plumbing.hpp"

namespace {

int running(void*, const pemo_cost_sample* s, double* value, pemo_cost_sample_grad* g, char*,
            size_t) {
  *value = 0.0;
  for (uint32_t i = 0; i < s->nq; ++i) {
    *value += s->tau[i] * s->tau[i];
    g->tau[i] = 2.0 * s->tau[i];
  }
  return PEMO_COST_OK;
}
// z = (t, q, qd, qdd, tau): tau starts at 1 + 3 nq; column-major n_z x n_z.
int runningHessian(void*, const pemo_cost_sample* s, double* hess, int32_t* supplied, char*,
                   size_t) {
  const uint32_t nz = 1 + 4 * s->nq;
  for (uint32_t i = 0; i < s->nq; ++i) {
    const uint32_t m = 1 + 3 * s->nq + i;
    hess[m * nz + m] = 2.0;
  }
  *supplied = 1;
  return PEMO_COST_OK;
}

using HessianFn = int (*)(void*, const pemo_cost_sample*, double*, int32_t*, char*, size_t);

// The ABI 1 descriptor with the second derivatives appended, as that header declared them.
struct DescriptorWithHessian {
  pemo_cost_descriptor head;
  HessianFn running_hessian;
  HessianFn terminal_hessian;
};

}  // namespace

extern "C" PEMO_COST_EXPORT const pemo_cost_descriptor* pemo_cost_plugin_entry(void) {
  static const DescriptorWithHessian descriptor = {
      {PEMO_COST_ABI_VERSION, sizeof(DescriptorWithHessian), "test_abi_v1_hessian", "1.0.0",
       PEMO_COST_BUILD_FINGERPRINT, &pemo_test_v1::create, &pemo_test_v1::destroy,
       &pemo_test_v1::wrenchJoints, &running, &pemo_test_v1::hasTerminal, &pemo_test_v1::terminal},
      &runningHessian,
      nullptr};
  return &descriptor.head;
}
