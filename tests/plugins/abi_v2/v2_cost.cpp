// A cost plugin of ABI 2 as it was before the link kinematics, built against that header
// (cost_abi_v2.h): its descriptor ends before `links`, and pemo must keep loading it and hand
// it samples it reads as before. L = Σ (τ_i / τmax_i)², with the limits ABI 2 brought.
#include "cost_abi_v2.h"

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
int hasTerminal(void*, int32_t* out, char*, size_t) {
  *out = 0;
  return PEMO_COST_OK;
}
int terminal(void*, const pemo_cost_sample*, double* value, pemo_cost_sample_grad*, char*, size_t) {
  *value = 0.0;
  return PEMO_COST_OK;
}
int running(void*, const pemo_cost_sample* s, double* value, pemo_cost_sample_grad* g, char*,
            size_t) {
  double v = 0.0;
  for (uint32_t i = 0; i < s->nq; ++i) {
    const double a = 1.0 / s->limits->effort[i];
    v += a * a * s->tau[i] * s->tau[i];
    g->tau[i] = 2.0 * a * a * s->tau[i];
  }
  *value = v;
  return PEMO_COST_OK;
}

const pemo_cost_parameter kNone{};

}  // namespace

extern "C" PEMO_COST_EXPORT const pemo_cost_descriptor* pemo_cost_plugin_entry(void) {
  static const pemo_cost_descriptor descriptor = {PEMO_COST_ABI_VERSION,
                                                  sizeof(pemo_cost_descriptor),
                                                  "test_abi_v2",
                                                  "2.0.0",
                                                  PEMO_COST_BUILD_FINGERPRINT,
                                                  &create,
                                                  &destroy,
                                                  &wrenchJoints,
                                                  &running,
                                                  &hasTerminal,
                                                  &terminal,
                                                  nullptr,
                                                  nullptr,
                                                  0,
                                                  &kNone};
  return &descriptor;
}
