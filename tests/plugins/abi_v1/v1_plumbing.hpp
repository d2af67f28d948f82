// The functions every hand-written ABI 1 test plugin here shares: a stateless cost that reads
// no wrenches and has no terminal term. Each plugin adds its own running (and Hessian).
#pragma once

#include "cost_abi_v1.h"

namespace pemo_test_v1 {

inline int create(const char*, const pemo_cost_model_info*, void** out, char*, size_t) {
  static int object = 0;
  *out = &object;
  return PEMO_COST_OK;
}
inline void destroy(void*) {}
inline int wrenchJoints(void*, uint32_t* count, const char* const** names, char*, size_t) {
  *count = 0;
  *names = nullptr;
  return PEMO_COST_OK;
}
inline int hasTerminal(void*, int32_t* out, char*, size_t) {
  *out = 0;
  return PEMO_COST_OK;
}
inline int terminal(void*, const pemo_cost_sample*, double* value, pemo_cost_sample_grad*, char*,
                    size_t) {
  *value = 0.0;
  return PEMO_COST_OK;
}

}  // namespace pemo_test_v1
