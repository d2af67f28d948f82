#include "nlp/exact_hessian.hpp"

namespace pemo::tasks::detail {

ExactHessian::ExactHessian(const multibody::Model& model, const SplineVariables& variables,
                           const SampleDynamics& dynamics, SampleState& state, CostTerm& cost,
                           const std::vector<PlacedSet>& sets)
    : model_(model),
      variables_(variables),
      dynamics_(dynamics),
      state_(state),
      cost_(cost),
      sets_(sets),
      elements_(variables, sets),
      curvature_(cost.cost()),
      second_(model) {
  const int J = variables.numJoints();
  const int S = variables.numSamples();
  const int Y = 3 * J + 1;
  const int E = elements_.size();
  const int Z = curvature_.size();
  for (const auto& placed : sets) setLambda_.emplace_back(placed.set->numRows());
  sWeights_.resize(3 * J, S);
  tauWeights_.resize(J, S);
  tauWeight_.resize(J);
  wrenchWeight_.resize(curvature_.wrenchSize());
  gz_.resize(Z);
  linkWeight_.resize(curvature_.linkSize());
  gl_.resize(Y);
  gy_.resize(3 * J);
  hz_.resize(Z, Z);
  pz_ = Eigen::MatrixXd::Zero(Z, Y);
  hl_.resize(Y, Y);
  hy_.resize(Y, Y);
  hm_.resize(Z, Y);
  d_.resize(3 * J);
  c_ = Eigen::VectorXd::Zero(Y);
  hc_.resize(Y);
  b_.resize(E, E);
}

void ExactHessian::evaluate(const Eigen::VectorXd& x, double objFactor,
                            const Eigen::VectorXd& lambda, Eigen::Ref<Eigen::VectorXd> values) {
  (void)x;  // the shared state holds the derivative pass at x
  values.setZero();
  sWeights_.setZero();
  tauWeights_.setZero();
  for (std::size_t s = 0; s < sets_.size(); ++s) {
    const auto& placed = sets_[s];
    auto& local = setLambda_[s];
    for (int row = 0; row < placed.set->numRows(); ++row)
      local[row] = lambda[placed.rows[static_cast<std::size_t>(row)]];
    placed.set->addElementWeights(local, sWeights_, tauWeights_);
    placed.set->addSecondDerivatives(state_, local, {values, elements_.setPositions(s)});
  }
  for (int k = 0; k < variables_.numSamples(); ++k) {
    sampleHessian(k, objFactor);
    toSplineCoordinates(k);
    elements_.add(k, b_, values);
  }
}

void ExactHessian::sampleHessian(int k, double objFactor) {
  const int J = variables_.numJoints();
  hy_.setZero();
  gy_ = sWeights_.col(k);
  tauWeight_ = tauWeights_.col(k);
  wrenchWeight_.setZero();
  const double c = objFactor * cost_.scale();
  if (c != 0.0) {
    if (cost_.weight(k) != 0.0) addCostTerm(k, true, c);
    if (cost_.terminalAt(k)) addCostTerm(k, false, c);
  }
  if (tauWeight_.isZero(0.0) && wrenchWeight_.isZero(0.0)) return;
  multibody::computeInverseDynamicsSecondDerivatives(
      model_, dynamics_.data(), second_, state_.q.col(k), state_.qd.col(k), state_.qdd.col(k),
      tauWeight_, cost_.cost().wrenchJointIndices(), wrenchWeight_);
  hy_.topLeftCorner(3 * J, 3 * J) += second_.hessian;
  gy_ += second_.gradient;
}

void ExactHessian::addCostTerm(int k, bool running, double c) {
  const int J = variables_.numJoints();
  const int T = 3 * J;  // index of t_f in y
  const bool links = curvature_.linkSize() > 0;
  const CostSample& sample = cost_.sampleAt(k, state_, links);
  curvature_.evaluate(running, sample, gz_, hz_);
  // A cost that does not depend on the sample (time-optimal's L = 1) adds nothing.
  const bool curved = !hz_.isZero(0.0);
  if (!curved && gz_.isZero(0.0)) return;
  // z(y): t = τ_k t_f, (q, q̇, q̈) = y's, τ(y), W(y); its Jacobian P (the t_f column only at t).
  pz_(0, T) = variables_.samples().taus[k];
  pz_.block(curvature_.offsetQ(), 0, 3 * J, 3 * J).setIdentity();
  pz_.block(curvature_.offsetTau(), 0, J, 3 * J) = state_.dtau[static_cast<std::size_t>(k)];
  const auto& dwrench = state_.dwrench[static_cast<std::size_t>(k)];
  pz_.block(curvature_.offsetWrench(), 0, dwrench.rows(), 3 * J) = dwrench;
  if (links)
    pz_.block(curvature_.offsetLink(), 0, curvature_.linkSize(), 3 * J) = cost_.linkJacobian();
  gl_.noalias() = pz_.transpose() * gz_;
  // The running term is c t_f w_k L, the terminal one c Φ.
  const double f = running ? cost_.weight(k) * state_.tf : 1.0;
  if (curved) {
    hm_.noalias() = hz_ * pz_;
    hl_.noalias() = pz_.transpose() * hm_;
    hy_.noalias() += (c * f) * hl_;
  }
  if (running) {
    const double df = c * cost_.weight(k);
    hy_.row(T) += df * gl_.transpose();
    hy_.col(T) += df * gl_;
  }
  // The parts through τ and W: their weights in the multibody second derivatives.
  gy_ += (c * f) * gz_.segment(curvature_.offsetQ(), 3 * J);
  tauWeight_ += (c * f) * gz_.segment(curvature_.offsetTau(), J);
  wrenchWeight_ += (c * f) * gz_.segment(curvature_.offsetWrench(), wrenchWeight_.size());
  if (!links) return;
  // The links' part of ∂Ψ/∂y, and their kinematics' curvature weighted by ∂ℓ/∂ζ.
  const auto gLink = gz_.segment(curvature_.offsetLink(), curvature_.linkSize());
  gy_.noalias() += (c * f) * cost_.linkJacobian().transpose() * gLink;
  linkWeight_ = (c * f) * gLink;
  cost_.links().addCurvature(state_.q.col(k), state_.qd.col(k), state_.qdd.col(k), linkWeight_,
                             hy_.topLeftCorner(3 * J, 3 * J));
}

void ExactHessian::toSplineCoordinates(int k) {
  const int J = variables_.numJoints();
  const int T = 3 * J;
  const double tf = state_.tf;
  const bool freeTime = elements_.size() > T;
  // y = (q, v / t_f, a / t_f², t_f) of u = (q, v, a [, t_f]): M = ∂y/∂u is diagonal (d) on
  // (q, v, a) plus, with t_f free, a column c at t_f, so B = Mᵀ ∇²Ψ M takes O(E²) by entries
  // instead of two dense products.
  for (int i = 0; i < J; ++i) {
    d_[i] = 1.0;
    d_[J + i] = 1.0 / tf;
    d_[2 * J + i] = 1.0 / (tf * tf);
  }
  for (int b = 0; b < T; ++b)
    for (int a = 0; a < T; ++a) b_(a, b) = d_[a] * d_[b] * hy_(a, b);
  if (!freeTime) return;
  c_.segment(J, J) = -state_.qd.col(k) / tf;
  c_.segment(2 * J, J) = -2.0 * state_.qdd.col(k) / tf;
  c_[T] = 1.0;
  hc_.noalias() = hy_.rightCols(2 * J + 1) * c_.tail(2 * J + 1);
  for (int a = 0; a < T; ++a) {
    b_(a, T) = d_[a] * hc_[a];
    b_(T, a) = b_(a, T);
  }
  b_(T, T) = c_.dot(hc_);
  // The map's own curvature: ∂²q̇/∂v∂t_f = -1/t_f², ∂²q̇/∂t_f² = 2 q̇/t_f², ∂²q̈/∂a∂t_f =
  // -2/t_f³, ∂²q̈/∂t_f² = 6 q̈/t_f².
  const auto gqd = gy_.segment(J, J);
  const auto gqdd = gy_.segment(2 * J, J);
  for (int i = 0; i < J; ++i) {
    const double va = -gqd[i] / (tf * tf);
    const double aa = -2.0 * gqdd[i] / (tf * tf * tf);
    b_(J + i, T) += va;
    b_(T, J + i) += va;
    b_(2 * J + i, T) += aa;
    b_(T, 2 * J + i) += aa;
  }
  b_(T, T) += (2.0 * gqd.dot(state_.qd.col(k)) + 6.0 * gqdd.dot(state_.qdd.col(k))) / (tf * tf);
}

}  // namespace pemo::tasks::detail
