// A cost on the hand, with hand-written derivatives: the squared acceleration of a tool point,
//   L = w |a_p|²,
// a_p the acceleration [m/s²] of the point `offset` (in the frame of `link`), in the root frame.
// The cost asks pemo for that point's kinematics (links()), and differentiates L with respect to
// a_p only; pemo chains that through the arm's kinematics to q, q̇ and q̈. It also gives its
// second derivatives in a_p (pemo adds the kinematics' own curvature for the exact Hessian).
// `pemo plugins check tool_acceleration --problem FILE` confirms both.
#include <array>

#include <pemo/tasks/cost_sdk.hpp>

namespace {

class ToolAcceleration : public pemo::sdk::Cost {
 public:
  static constexpr std::array parameters{
      pemo::sdk::Parameter{"link", PEMO_COST_PARAM_STRING, nullptr,
                           "URDF link carrying the tool point"},
      pemo::sdk::Parameter{"offset", PEMO_COST_PARAM_NUMBERS, "[0, 0, 0]",
                           "tool point in the link frame [m]"},
      pemo::sdk::Parameter{"weight", PEMO_COST_PARAM_NUMBER, "1.0",
                           "factor w of the squared acceleration [s^3/m^2]"}};

  ToolAcceleration(const pemo::sdk::Params& params, const pemo::sdk::ModelInfo&)
      : weight_(params.number("weight")) {
    if (!(weight_ > 0.0)) throw pemo::sdk::ParamError("parameter 'weight': must be > 0");
    const auto offset = params.numbers("offset", {}, 3);
    // "link" is the key pemo names if the model has no such link.
    tool_ = {params.string("link"), Eigen::Vector3d(offset[0], offset[1], offset[2]), "link"};
  }

  std::vector<pemo::sdk::LinkRequest> links() const override { return {tool_}; }

  double running(const pemo::sdk::Sample& s, pemo::sdk::Gradient& g) const override {
    const Eigen::Vector3d a = s.linkAcceleration(0);
    g.linkAcceleration(0) = 2.0 * weight_ * a;
    return weight_ * a.squaredNorm();
  }

  bool runningHessian(const pemo::sdk::Sample&, pemo::sdk::Hessian& h) const override {
    for (int c = 0; c < 3; ++c) {
      const int i = h.link(0, PEMO_COST_LINK_ACCELERATION + c);
      h.matrix(i, i) = 2.0 * weight_;
    }
    return true;
  }

 private:
  double weight_;
  pemo::sdk::LinkRequest tool_;
};

}  // namespace

PEMO_COST_PLUGIN(ToolAcceleration, "tool_acceleration", "1.0.0")
