// A cost plugin of the first descriptor layout, built against that header (cost_abi_v1.h), by
// hand as its authors wrote them: pemo must keep loading it and, since it has no second
// derivatives, differentiate its gradient. L = Σ τ_i² + q_0² q̇_0² (not quadratic, so the
// differences are not exact by accident).
#include "v1_plumbing.hpp"

namespace {

int running(void*, const pemo_cost_sample* s, double* value, pemo_cost_sample_grad* g, char*,
            size_t) {
  double v = 0.0;
  for (uint32_t i = 0; i < s->nq; ++i) {
    v += s->tau[i] * s->tau[i];
    g->tau[i] = 2.0 * s->tau[i];
  }
  const double q = s->q[0];
  const double qd = s->qd[0];
  *value = v + q * q * qd * qd;
  g->q[0] = 2.0 * q * qd * qd;
  g->qd[0] = 2.0 * q * q * qd;
  return PEMO_COST_OK;
}

}  // namespace

extern "C" PEMO_COST_EXPORT const pemo_cost_descriptor* pemo_cost_plugin_entry(void) {
  static const pemo_cost_descriptor descriptor = {PEMO_COST_ABI_VERSION,
                                                  sizeof(pemo_cost_descriptor),
                                                  "test_abi_v1",
                                                  "1.0.0",
                                                  PEMO_COST_BUILD_FINGERPRINT,
                                                  &pemo_test_v1::create,
                                                  &pemo_test_v1::destroy,
                                                  &pemo_test_v1::wrenchJoints,
                                                  &running,
                                                  &pemo_test_v1::hasTerminal,
                                                  &pemo_test_v1::terminal};
  return &descriptor;
}
