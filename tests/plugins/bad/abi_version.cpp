// A plugin from a future pemo: its ABI version is not the host's, so nothing else in its
// descriptor may be trusted or called.
#include <pemo/tasks/cost_abi.h>

extern "C" PEMO_COST_EXPORT const pemo_cost_descriptor* pemo_cost_plugin_entry(void) {
  static const pemo_cost_descriptor descriptor = {PEMO_COST_ABI_VERSION + 1,
                                                  sizeof(pemo_cost_descriptor),
                                                  "test_abi_version",
                                                  "0",
                                                  "",
                                                  nullptr,
                                                  nullptr,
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
