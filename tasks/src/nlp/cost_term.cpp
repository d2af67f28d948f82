#include "nlp/cost_term.hpp"

namespace pemo::tasks::detail {

CostTerm::CostTerm(const multibody::Model& model, const SplineVariables& variables,
                   const TaskSpec& spec, CostInstance& cost)
    : variables_(variables), cost_(cost), links_(model, cost) {
  const int J = variables.numJoints();
  const int S = variables.numSamples();
  weights_ = Eigen::VectorXd::Zero(S);
  const double h = 1.0 / (spec.trajectory.samples - 1);
  for (int k = 0; k < S; ++k)
    if (variables.uniformSample(k)) weights_[k] = k == 0 || k == S - 1 ? h / 2 : h;
  sample_ = cost.makeSample();
  gradient_ = cost.makeGradient();
  linkJacobian_.resize(PEMO_COST_LINK_SIZE * links_.size(), 3 * J);
  gq_.resize(J);
  gqd_.resize(J);
  gqdd_.resize(J);
  grad_.resize(variables.size());
  elementGradients_ = Eigen::MatrixXd::Zero(3 * J + (variables.finalTimeIndex() >= 0 ? 1 : 0), S);
}

void CostTerm::begin(bool gradient) {
  value_ = 0.0;
  differentiate_ = gradient;
  if (!gradient) return;
  grad_.setZero();
  elementGradients_.setZero();
}

double CostTerm::end() {
  if (differentiate_) {
    grad_ *= scale_;
    elementGradients_ *= scale_;
  }
  return value_ * scale_;
}

const CostSample& CostTerm::sampleAt(int k, const SampleState& state, bool linkJacobian) {
  sample_.t = variables_.samples().taus[k] * state.tf;
  sample_.q = state.q.col(k);
  sample_.qd = state.qd.col(k);
  sample_.qdd = state.qdd.col(k);
  sample_.tau = state.tau.col(k);
  for (Eigen::Index w = 0; w < sample_.wrench.cols(); ++w)
    sample_.wrench.col(w) = state.wrench.col(k).segment<6>(6 * w);
  if (linkJacobian)
    links_.differentiate(sample_.q, sample_.qd, sample_.qdd, sample_.link, linkJacobian_);
  else
    links_.evaluate(sample_.q, sample_.qd, sample_.qdd, sample_.link);
  return sample_;
}

void CostTerm::add(int k, const SampleState& state, const multibody::Data& data) {
  const bool terminal = terminalAt(k);
  if (weights_[k] == 0.0 && !terminal) return;
  sampleAt(k, state, differentiate_);
  if (differentiate_) {
    addGradient(k, state, data);
    return;
  }
  const double tf = state.tf;
  if (weights_[k] != 0.0) value_ += tf * weights_[k] * cost_.running(sample_, gradient_);
  if (terminal) value_ += cost_.terminal(sample_, gradient_);
}

void CostTerm::addGradient(int k, const SampleState& state, const multibody::Data& data) {
  const int J = variables_.numJoints();
  const int p = variables_.basis().degree();
  const int tfIndex = variables_.finalTimeIndex();
  const double tf = state.tf;
  const bool terminal = terminalAt(k);
  auto& grad = grad_;
  // The running term carries the quadrature factor t_f w_k; the terminal term factor 1.
  for (int term = 0; term < 2; ++term) {
    const bool running = term == 0;
    if (running ? weights_[k] == 0.0 : !terminal) continue;
    const double value =
        running ? cost_.running(sample_, gradient_) : cost_.terminal(sample_, gradient_);
    value_ += running ? tf * weights_[k] * value : value;
    const double factor = running ? tf * weights_[k] : 1.0;
    const auto& g = gradient_;
    // noalias: products into preallocated vectors, no temporaries in the per-sample loop.
    gq_ = g.q;
    gqd_ = g.qd;
    gqdd_ = g.qdd;
    gq_.noalias() += data.dtau_dq.transpose() * g.tau;
    gqd_.noalias() += data.dtau_dqd.transpose() * g.tau;
    gqdd_.noalias() += data.dtau_dqdd.transpose() * g.tau;
    for (std::size_t w = 0; w < cost_.wrenchJointIndices().size(); ++w) {
      const auto gw = g.wrench.col(static_cast<Eigen::Index>(w));
      gq_.noalias() += data.dwrench_dq[w].transpose() * gw;
      gqd_.noalias() += data.dwrench_dqd[w].transpose() * gw;
      gqdd_.noalias() += data.dwrench_dqdd[w].transpose() * gw;
    }
    if (!links_.empty()) {
      const Eigen::Map<const Eigen::VectorXd> gl(g.link.data(), g.link.size());
      gq_.noalias() += linkJacobian_.leftCols(J).transpose() * gl;
      gqd_.noalias() += linkJacobian_.middleCols(J, J).transpose() * gl;
      gqdd_.noalias() += linkJacobian_.rightCols(J).transpose() * gl;
    }
    // The same gradient in the sample's spline coordinates, for an element-based Hessian.
    auto basis = elementGradients_.col(k);
    basis.head(J) += factor * gq_;
    basis.segment(J, J) += factor / tf * gqd_;
    basis.segment(2 * J, J) += factor / (tf * tf) * gqdd_;
    for (int i = 0; i < J; ++i)
      for (int r = 0; r <= p; ++r) {
        const int col = variables_.column(i, k, r);
        if (col < 0) continue;
        grad[col] += factor * (gq_[i] * variables_.basisAt(0, k, r) +
                               gqd_[i] * variables_.basisAt(1, k, r) / tf +
                               gqdd_[i] * variables_.basisAt(2, k, r) / (tf * tf));
      }
    if (tfIndex >= 0) {
      // At fixed τ: dt/dt_f = τ, dq̇/dt_f = -q̇/t_f, dq̈/dt_f = -2 q̈/t_f.
      const double chain = g.t * variables_.samples().taus[k] - gqd_.dot(state.qd.col(k)) / tf -
                           2.0 * gqdd_.dot(state.qdd.col(k)) / tf;
      const double dtf = (running ? weights_[k] * value : 0.0) + factor * chain;
      grad[tfIndex] += dtf;
      basis[3 * J] += dtf;
    }
  }
}

}  // namespace pemo::tasks::detail
