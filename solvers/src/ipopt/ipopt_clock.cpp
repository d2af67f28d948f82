#include "ipopt_clock.hpp"

#include <atomic>

namespace pemo::solvers::detail {

namespace {
std::atomic<bool> precise{false};
}  // namespace

void setIpoptPreciseClocks(bool value) {
  precise = value;
}

bool ipoptPreciseClocks() {
  return precise;
}

}  // namespace pemo::solvers::detail
