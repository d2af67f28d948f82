#include "nlp/sample_state.hpp"

#include "pemo/multibody/derivatives.hpp"
#include "pemo/multibody/dynamics.hpp"

namespace pemo::tasks::detail {

SampleDynamics::SampleDynamics(const multibody::Model& model, const SplineVariables& variables,
                               const std::vector<int>& wrenchJoints)
    : model_(model), variables_(variables), wrenchJoints_(wrenchJoints), data_(model) {
  data_.requestWrenchDerivatives(wrenchJoints);
  const int J = model.nq();
  q_.resize(J);
  qd_.resize(J);
  qdd_.resize(J);
}

SampleState SampleDynamics::makeState(bool derivatives) const {
  const int J = model_.nq();
  const int S = variables_.numSamples();
  SampleState state;
  state.D.resize(J, variables_.basis().numControlPoints());
  state.viaTimes.resize(static_cast<Eigen::Index>(variables_.spec().viaPoints.size()));
  state.q.resize(J, S);
  state.qd.resize(J, S);
  state.qdd.resize(J, S);
  state.tau.resize(J, S);
  const auto W = 6 * static_cast<Eigen::Index>(wrenchJoints_.size());
  state.wrench = Eigen::MatrixXd::Zero(W, S);
  if (derivatives) {
    state.dtau.assign(static_cast<std::size_t>(S), Eigen::MatrixXd::Zero(J, 3 * J));
    state.dwrench.assign(static_cast<std::size_t>(S), Eigen::MatrixXd::Zero(W, 3 * J));
  }
  return state;
}

void SampleDynamics::begin(const Eigen::VectorXd& x, SampleState& state) const {
  variables_.expand(x, state.D);
  state.tf = variables_.finalTime(x);
  variables_.viaTimes(x, state.viaTimes);
}

const multibody::Data& SampleDynamics::evaluate(int k, bool derivatives, SampleState& state) {
  const int p = variables_.basis().degree();
  const int first = variables_.samples().first[k];
  const double tf = state.tf;
  q_.setZero();
  qd_.setZero();
  qdd_.setZero();
  for (int r = 0; r <= p; ++r) {
    q_ += state.D.col(first + r) * variables_.basisAt(0, k, r);
    qd_ += state.D.col(first + r) * variables_.basisAt(1, k, r);
    qdd_ += state.D.col(first + r) * variables_.basisAt(2, k, r);
  }
  qd_ /= tf;
  qdd_ /= tf * tf;
  state.q.col(k) = q_;
  state.qd.col(k) = qd_;
  state.qdd.col(k) = qdd_;
  if (derivatives) {
    multibody::computeInverseDynamicsDerivatives(model_, data_, q_, qd_, qdd_, wrenchJoints_);
    const int J = model_.nq();
    auto& dtau = state.dtau[static_cast<std::size_t>(k)];
    dtau.leftCols(J) = data_.dtau_dq;
    dtau.middleCols(J, J) = data_.dtau_dqd;
    dtau.rightCols(J) = data_.dtau_dqdd;
    auto& dwrench = state.dwrench[static_cast<std::size_t>(k)];
    for (std::size_t w = 0; w < wrenchJoints_.size(); ++w) {
      const auto row = 6 * static_cast<Eigen::Index>(w);
      dwrench.block(row, 0, 6, J) = data_.dwrench_dq[w];
      dwrench.block(row, J, 6, J) = data_.dwrench_dqd[w];
      dwrench.block(row, 2 * J, 6, J) = data_.dwrench_dqdd[w];
    }
  } else {
    multibody::computeInverseDynamics(model_, data_, q_, qd_, qdd_);
  }
  state.tau.col(k) = data_.tau;
  for (std::size_t w = 0; w < wrenchJoints_.size(); ++w)
    state.wrench.col(k).segment<6>(6 * static_cast<Eigen::Index>(w)) =
        data_.wrench[wrenchJoints_[w]];
  return data_;
}

}  // namespace pemo::tasks::detail
