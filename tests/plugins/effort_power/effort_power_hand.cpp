// The cost of examples/plugins/effort_power with hand-written derivatives, to hold the
// automatic ones against: L = Σ_i (τ_i / τmax_i)² + w (τ_i q̇_i / (τmax_i q̇max_i))², the limits
// those in force in the sample.
#include <array>

#include <pemo/tasks/cost_sdk.hpp>

namespace {

class EffortPowerHand : public pemo::sdk::Cost {
 public:
  static constexpr std::array parameters{pemo::sdk::Parameter{
      "power_weight", PEMO_COST_PARAM_NUMBER, "1.0", "weight w of the normalized power term"}};

  EffortPowerHand(const pemo::sdk::Params& params, const pemo::sdk::ModelInfo&)
      : w_(params.number("power_weight")) {}

  double running(const pemo::sdk::Sample& s, pemo::sdk::Gradient& g) const override {
    double value = 0.0;
    for (Eigen::Index i = 0; i < s.tau.size(); ++i) {
      const double a = 1.0 / s.limits.effort[i];
      const double b = a / s.limits.velocity[i];
      const double tau = s.tau[i], qd = s.qd[i];
      value += a * a * tau * tau + w_ * b * b * tau * tau * qd * qd;
      g.tau[i] = 2.0 * a * a * tau + 2.0 * w_ * b * b * tau * qd * qd;
      g.qd[i] = 2.0 * w_ * b * b * tau * tau * qd;
    }
    return value;
  }

  bool runningHessian(const pemo::sdk::Sample& s, pemo::sdk::Hessian& h) const override {
    for (int i = 0; i < h.nq; ++i) {
      const double a = 1.0 / s.limits.effort[i];
      const double b = a / s.limits.velocity[i];
      const double tau = s.tau[i], qd = s.qd[i];
      h.matrix(h.tau(i), h.tau(i)) = 2.0 * a * a + 2.0 * w_ * b * b * qd * qd;
      h.matrix(h.qd(i), h.qd(i)) = 2.0 * w_ * b * b * tau * tau;
      h.matrix(h.tau(i), h.qd(i)) = h.matrix(h.qd(i), h.tau(i)) = 4.0 * w_ * b * b * tau * qd;
    }
    return true;
  }

 private:
  double w_;
};

}  // namespace

PEMO_COST_PLUGIN(EffortPowerHand, "test_effort_power_hand", "1.0.0")
