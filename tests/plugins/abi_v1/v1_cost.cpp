// A cost plugin of the first descriptor layout, built against that header (cost_abi_v1.h), by
// hand as its authors wrote them: pemo must keep loading it and, since it has no second
// derivatives, differentiate its gradient. L = Σ τ_i² + q_0² q̇_0² (not quadratic, so the
// differences are not exact by accident).
#include "cost_abi_v1.h"

namespace {

int create(const char*, const pemo_cost_model_info*, void** out, char*, size_t) {
  static int object = 0;
  *out = &object;
  return PEMO_COST_OK;
}
void destroy(void*) {}
int wrenchJoints(void*, uint32_t* count, const char* const** names, char*, size_t) {
  *count = 0;
  *names = nullptr;
  return PEMO_COST_OK;
}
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
int hasTerminal(void*, int32_t* out, char*, size_t) {
  *out = 0;
  return PEMO_COST_OK;
}
int terminal(void*, const pemo_cost_sample*, double* value, pemo_cost_sample_grad*, char*, size_t) {
  *value = 0.0;
  return PEMO_COST_OK;
}

}  // namespace

extern "C" PEMO_COST_EXPORT const pemo_cost_descriptor* pemo_cost_plugin_entry(void) {
  static const pemo_cost_descriptor descriptor = {PEMO_COST_ABI_VERSION,
                                                  sizeof(pemo_cost_descriptor),
                                                  "test_abi_v1",
                                                  "1.0.0",
                                                  PEMO_COST_BUILD_FINGERPRINT,
                                                  &create,
                                                  &destroy,
                                                  &wrenchJoints,
                                                  &running,
                                                  &hasTerminal,
                                                  &terminal};
  return &descriptor;
}
