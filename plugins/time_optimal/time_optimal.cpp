// Time-optimal motion, eq. (7) of the paper: J = integral of 1 dt = t_f.
#include <pemo/tasks/cost_sdk.hpp>

namespace {

class TimeOptimal : public pemo::sdk::Cost {
 public:
  TimeOptimal(const pemo::sdk::Params& params, const pemo::sdk::ModelInfo&) {
    params.rejectUnknown({});
  }

  double running(const pemo::sdk::Sample&, pemo::sdk::Gradient&) const override { return 1.0; }
  bool runningHessian(const pemo::sdk::Sample&, pemo::sdk::Hessian&) const override {
    return true;  // L = 1: all zero, as pemo hands it over
  }
};

}  // namespace

PEMO_COST_PLUGIN(TimeOptimal, "time_optimal", "1.0.0")
