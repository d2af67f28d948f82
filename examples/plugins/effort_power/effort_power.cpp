// Normalized effort plus mechanical power, written once with pemo's automatic differentiation:
//   L = Σ_i (τ_i / τmax_i)² + w (τ_i q̇_i / (τmax_i q̇max_i))²
// with the limits in force for the problem (the URDF's after the problem file's `limits:`),
// so that nothing here goes stale when they change. pemo gets exact first and second
// derivatives from AutoDiffCost; `pemo plugins check effort_power --problem FILE` confirms them.
#include <array>

#include <pemo/tasks/cost_autodiff.hpp>

namespace {

class EffortPower : public pemo::sdk::AutoDiffCost<EffortPower> {
 public:
  static constexpr std::array parameters{pemo::sdk::Parameter{
      "power_weight", PEMO_COST_PARAM_NUMBER, "1.0", "weight w of the normalized power term"}};

  EffortPower(const pemo::sdk::Params& params, const pemo::sdk::ModelInfo&)
      : w_(params.number("power_weight")) {
    if (!(w_ >= 0.0)) throw pemo::sdk::ParamError("parameter 'power_weight': must be >= 0");
  }

  template <class S>
  S runningValue(const pemo::sdk::SampleOf<S>& s) const {
    S value(0.0);
    for (Eigen::Index i = 0; i < s.tau.size(); ++i) {
      const double a = 1.0 / s.limits->effort[i];
      const double b = a / s.limits->velocity[i];
      const S power = s.tau[i] * s.qd[i];
      value += a * a * s.tau[i] * s.tau[i] + w_ * b * b * power * power;
    }
    return value;
  }

 private:
  double w_;
};

}  // namespace

PEMO_COST_PLUGIN(EffortPower, "effort_power", "1.0.0")
