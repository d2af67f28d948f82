// The entry exists but hands back no descriptor.
#include <pemo/tasks/cost_abi.h>

extern "C" PEMO_COST_EXPORT const pemo_cost_descriptor* pemo_cost_plugin_entry(void) {
  return nullptr;
}
