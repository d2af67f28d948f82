// Joint load, eq. (16) of the paper: L = Qc^T W Qc with Qc = (f, m, tau) of one joint, the
// seven-vector of its constraint wrench and joint force. W is diagonal: the entries mix newtons
// and newton metres, and a user weighs each kind, not their products.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <pemo/tasks/cost_sdk.hpp>

namespace {

using pemo::sdk::ParamError;

class JointLoad : public pemo::sdk::Cost {
 public:
  static constexpr std::array parameters{
      pemo::sdk::Parameter{"joint", PEMO_COST_PARAM_STRING, "null",
                           "joint whose load Qc = (f, m, tau) is minimized (default: the first)"},
      pemo::sdk::Parameter{"weights", PEMO_COST_PARAM_NUMBERS, "[1, 1, 1, 1, 1, 1, 1]",
                           "diagonal of W, 7 numbers >= 0 for fx fy fz [1/N^2] mx my mz tau "
                           "[1/(N m)^2]"}};

  JointLoad(const pemo::sdk::Params& params, const pemo::sdk::ModelInfo& model) {
    if (model.nq() == 0) throw ParamError("the model has no joints");
    joint_ = params.string("joint", model.jointNames().front());
    index_ = model.jointIndex(joint_);
    const std::vector<double> w = params.numbers("weights", std::vector<double>(7, 1.0), 7);
    for (int i = 0; i < 7; ++i) {
      if (!std::isfinite(w[i]) || w[i] < 0.0)
        throw ParamError("parameter 'weights': entry " + std::to_string(i) +
                         " must be a finite number >= 0");
      weights_[i] = w[i];
    }
    if (weights_.maxCoeff() <= 0.0) throw ParamError("parameter 'weights': all zero");
  }

  std::vector<std::string> wrenchJoints() const override { return {joint_}; }

  double running(const pemo::sdk::Sample& s, pemo::sdk::Gradient& g) const override {
    const auto wrench = s.wrenches.col(0);
    const double tau = s.tau[index_];
    const auto w6 = weights_.head<6>().array();
    g.wrenches.col(0) = (2.0 * w6 * wrench.array()).matrix();
    g.tau[index_] = 2.0 * weights_[6] * tau;
    return (w6 * wrench.array().square()).sum() + weights_[6] * tau * tau;
  }

  // Diagonal: 2 W on the wrench and on the joint's own force.
  bool runningHessian(const pemo::sdk::Sample&, pemo::sdk::Hessian& h) const override {
    for (int c = 0; c < 6; ++c) h.matrix(h.wrench(0, c), h.wrench(0, c)) = 2.0 * weights_[c];
    h.matrix(h.tau(index_), h.tau(index_)) = 2.0 * weights_[6];
    return true;
  }

 private:
  std::string joint_;
  int index_ = 0;
  Eigen::Matrix<double, 7, 1> weights_;
};

}  // namespace

PEMO_COST_PLUGIN(JointLoad, "joint_load", "1.0.0")
