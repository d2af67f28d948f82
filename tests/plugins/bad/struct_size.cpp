// Same ABI version but a descriptor of another size: built against a cost_abi.h with a field
// pemo does not know.
#include <pemo/tasks/cost_abi.h>

extern "C" PEMO_COST_EXPORT const pemo_cost_descriptor* pemo_cost_plugin_entry(void) {
  static const pemo_cost_descriptor descriptor = {PEMO_COST_ABI_VERSION,
                                                  sizeof(pemo_cost_descriptor) + sizeof(void*),
                                                  "test_struct_size",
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
