// Version and size match, but a function the host must call is missing.
#include <pemo/tasks/cost_abi.h>

namespace {
int create(const char*, const pemo_cost_model_info*, void** out, char*, size_t) {
  *out = nullptr;
  return PEMO_COST_OK;
}
void destroy(void*) {}
}  // namespace

extern "C" PEMO_COST_EXPORT const pemo_cost_descriptor* pemo_cost_plugin_entry(void) {
  static const pemo_cost_descriptor descriptor = {PEMO_COST_ABI_VERSION,
                                                  sizeof(pemo_cost_descriptor),
                                                  "test_missing_function",
                                                  "0",
                                                  "",
                                                  &create,
                                                  &destroy,
                                                  nullptr,
                                                  nullptr,
                                                  nullptr,
                                                  nullptr,
                                                  nullptr,
                                                  nullptr,
                                                  0,
                                                  nullptr,
                                                  nullptr};
  return &descriptor;
}
