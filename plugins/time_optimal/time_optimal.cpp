// Time-optimal motion, eq. (7) of the paper: J = integral of 1 dt = t_f.
#include <array>

#include <pemo/tasks/cost_sdk.hpp>

namespace {

class TimeOptimal : public pemo::sdk::Cost {
 public:
  static constexpr std::array<pemo::sdk::Parameter, 0> parameters{};

  TimeOptimal(const pemo::sdk::Params&, const pemo::sdk::ModelInfo&) {}

  double running(const pemo::sdk::Sample&, pemo::sdk::Gradient&) const override { return 1.0; }
  bool runningHessian(const pemo::sdk::Sample&, pemo::sdk::Hessian&) const override {
    return true;  // L = 1: all zero, as pemo hands it over
  }
};

}  // namespace

PEMO_COST_PLUGIN(TimeOptimal, "time_optimal", "1.0.0")
