// Effort plus mechanical power, L = Σ τ_i² + (τ_i q̇_i)², with the sign of ∂L/∂q̇ flipped: the
// mistake the derivative check must catch (a solve with it "succeeds" far from the optimum).
#include <pemo/tasks/cost_sdk.hpp>

namespace {

class FlippedSign : public pemo::sdk::Cost {
 public:
  FlippedSign(const pemo::sdk::Params& params, const pemo::sdk::ModelInfo&) {
    params.rejectUnknown({});
  }
  double running(const pemo::sdk::Sample& s, pemo::sdk::Gradient& g) const override {
    const Eigen::ArrayXd power = s.tau.array() * s.qd.array();
    g.tau = (2.0 * s.tau.array() + 2.0 * power * s.qd.array()).matrix();
    g.qd = (2.0 * power * s.tau.array()).matrix();
    g.qd = -g.qd;  // the bug
    return s.tau.squaredNorm() + power.square().sum();
  }
};

}  // namespace

PEMO_COST_PLUGIN(FlippedSign, "test_flipped_sign", "0.0.1")
