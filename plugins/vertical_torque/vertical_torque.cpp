// Vertical torque, eq. (17) of the paper: maximize the squared moment about the vertical that
// one joint's parent exerts on the arm, written as the minimization of L = -(m . up)^2.
// up = -g/|g|, expressed in the joint's pre-motion frame, where the wrench is resolved.
//
// The joint's frame must be fixed to the root, because only then is "up" a constant direction
// in it.
#include <array>
#include <string>
#include <vector>

#include <pemo/tasks/cost_sdk.hpp>

namespace {

using pemo::sdk::ParamError;

class VerticalTorque : public pemo::sdk::Cost {
 public:
  static constexpr std::array parameters{pemo::sdk::Parameter{
      "joint", PEMO_COST_PARAM_STRING, "null",
      "joint whose vertical moment is maximized, mounted on the root (default: the first)"}};

  VerticalTorque(const pemo::sdk::Params& params, const pemo::sdk::ModelInfo& model) {
    if (model.nq() == 0) throw ParamError("the model has no joints");
    joint_ = params.string("joint", model.jointNames().front());
    const int index = model.jointIndex(joint_);
    if (!model.jointFrameFixed(index)) {
      std::string fixed;
      for (int j = 0; j < model.nq(); ++j)
        if (model.jointFrameFixed(j)) fixed += (fixed.empty() ? "" : ", ") + model.jointNames()[j];
      throw ParamError("joint '" + joint_ +
                       "': its frame moves with the joints before it, so the vertical is not "
                       "fixed in it; choose a joint mounted on the root (" +
                       fixed + ")");
    }
    const double g = model.gravity().norm();
    if (!(g > 0.0)) throw ParamError("gravity is zero, so there is no vertical direction");
    // The rotation maps joint-frame vectors to the root frame; its transpose maps back.
    up_ = model.jointRotation(index).transpose() * (-model.gravity() / g);
  }

  std::vector<std::string> wrenchJoints() const override { return {joint_}; }

  double running(const pemo::sdk::Sample& s, pemo::sdk::Gradient& g) const override {
    const double vertical = s.wrenches.col(0).tail<3>().dot(up_);
    g.wrenches.col(0).tail<3>() = -2.0 * vertical * up_;
    return -vertical * vertical;
  }

  // The moment's block is -2 up upᵀ, everything else zero.
  bool runningHessian(const pemo::sdk::Sample&, pemo::sdk::Hessian& h) const override {
    h.matrix.block<3, 3>(h.wrench(0, 3), h.wrench(0, 3)) = -2.0 * up_ * up_.transpose();
    return true;
  }

 private:
  std::string joint_;
  Eigen::Vector3d up_;
};

}  // namespace

PEMO_COST_PLUGIN(VerticalTorque, "vertical_torque", "1.0.0")
