// Minimal effort: L = tau^T W tau, the integral of the weighted squared joint forces, with
// hand-written derivatives (examples/plugins/effort_power lets pemo's autodiff write them).
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <pemo/tasks/cost_sdk.hpp>

namespace {

class MinEffort : public pemo::sdk::Cost {
 public:
  // pemo checks the problem file's `cost.parameters` against these (a typo is an error naming
  // its line) and `pemo plugins --json` lists them.
  static constexpr std::array parameters{
      pemo::sdk::Parameter{"weights", PEMO_COST_PARAM_NUMBERS, "null",
                           "diagonal of W, one number >= 0 per joint [1/(N m)^2] (default all 1)"}};

  MinEffort(const pemo::sdk::Params& params, const pemo::sdk::ModelInfo& model) {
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

  // Constant: 2 W on tau. Supplying it spares pemo differencing the gradient for the exact
  // Hessian.
  bool runningHessian(const pemo::sdk::Sample&, pemo::sdk::Hessian& h) const override {
    for (int j = 0; j < h.nq; ++j) h.matrix(h.tau(j), h.tau(j)) = 2.0 * weights_[j];
    return true;
  }

 private:
  Eigen::VectorXd weights_;
};

}  // namespace

PEMO_COST_PLUGIN(MinEffort, "min_effort", "1.0.0")
