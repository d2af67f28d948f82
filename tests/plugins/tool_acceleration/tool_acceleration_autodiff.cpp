// The example's tool-point acceleration cost (examples/plugins/tool_acceleration) written with
// the automatic-derivative helper, to check that link quantities work in a templated value and
// give the hand-written derivatives. With `hessian: false` it supplies none, so pemo takes the
// differences fallback for the plugin's part of the exact Hessian.
#include <array>

#include <pemo/tasks/cost_autodiff.hpp>

namespace {

class ToolAccelerationAutodiff : public pemo::sdk::AutoDiffCost<ToolAccelerationAutodiff> {
 public:
  static constexpr std::array parameters{
      pemo::sdk::Parameter{"link", PEMO_COST_PARAM_STRING, nullptr, "link of the tool point"},
      pemo::sdk::Parameter{"offset", PEMO_COST_PARAM_NUMBERS, "[0, 0, 0]",
                           "tool point in the link frame [m]"},
      pemo::sdk::Parameter{"weight", PEMO_COST_PARAM_NUMBER, "1.0", "factor w [s^3/m^2]"},
      pemo::sdk::Parameter{"hessian", PEMO_COST_PARAM_BOOLEAN, "true",
                           "supply the second derivatives"}};

  ToolAccelerationAutodiff(const pemo::sdk::Params& params, const pemo::sdk::ModelInfo&)
      : weight_(params.number("weight")), hessian_(params.boolean("hessian", true)) {
    const auto offset = params.numbers("offset", {}, 3);
    tool_ = {params.string("link"), Eigen::Vector3d(offset[0], offset[1], offset[2]), "link"};
  }

  std::vector<pemo::sdk::LinkRequest> links() const override { return {tool_}; }

  template <class S>
  S runningValue(const pemo::sdk::SampleOf<S>& s) const {
    return weight_ * s.linkAcceleration(0).squaredNorm();
  }

  bool runningHessian(const pemo::sdk::Sample& s, pemo::sdk::Hessian& h) const override {
    return hessian_ && AutoDiffCost::runningHessian(s, h);
  }

 private:
  double weight_;
  bool hessian_;
  pemo::sdk::LinkRequest tool_;
};

}  // namespace

PEMO_COST_PLUGIN(ToolAccelerationAutodiff, "test_tool_acceleration_autodiff", "1.0.0")
