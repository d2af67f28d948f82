// Minimal effort: L = tau^T W tau, the integral of the weighted squared joint forces.
//
// Parameters (all optional):
//   weights: one number per joint (>= 0), default all 1.
#include <cmath>
#include <string>
#include <vector>

#include <pemo/tasks/cost_sdk.hpp>

namespace {

class MinEffort : public pemo::sdk::Cost {
 public:
  MinEffort(const pemo::sdk::Params& params, const pemo::sdk::ModelInfo& model) {
    // Anything else in the problem file's `cost.params` is a typo; say so.
    params.rejectUnknown({"weights"});
    const auto n = static_cast<std::size_t>(model.nq());
    const std::vector<double> w = params.numbers("weights", std::vector<double>(n, 1.0), n);
    weights_ = Eigen::Map<const Eigen::VectorXd>(w.data(), model.nq());
    for (int j = 0; j < model.nq(); ++j)
      if (!std::isfinite(weights_[j]) || weights_[j] < 0.0)
        throw pemo::sdk::ParamError("parameter 'weights': the entry for joint '" +
                                    model.jointNames()[j] + "' must be >= 0");
  }

  // Reads tau only; pemo fills the gradient with zeros first, so only dL/dtau is written.
  double running(const pemo::sdk::Sample& s, pemo::sdk::Gradient& g) const override {
    g.tau = 2.0 * weights_.cwiseProduct(s.tau);
    return s.tau.dot(weights_.cwiseProduct(s.tau));
  }

 private:
  Eigen::VectorXd weights_;
};

}  // namespace

PEMO_COST_PLUGIN(MinEffort, "min_effort", "1.0.0")
