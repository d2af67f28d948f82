// libFuzzer target: URDF text -> loadUrdfString -> inverse dynamics (see fuzz_entry.hpp).
#include "fuzz_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pemo::fuzz::fuzzUrdfOnce(data, size);
  return 0;
}
