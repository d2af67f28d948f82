#pragma once
/// @file second_derivatives.hpp
/// Exact second derivatives of the joint forces and reaction wrenches, contracted with
/// weights: the Hessian a Lagrangian with multipliers on tau and on wrench components needs.

#include <Eigen/Core>

#include <memory>
#include <vector>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/model.hpp"

namespace pemo::multibody {

namespace detail {
struct SecondOrderWorkspace;
}

/// Outputs and workspace of computeInverseDynamicsSecondDerivatives() for one Model
/// (N = model.nq()), all allocated here. x = (q, qd, qdd) (3N) and
/// phi(x) = sum_i lambda_i tau_i(x) + sum_k mu_k . W_k(x) with the caller's weights.
struct SecondDerivativesData {
  explicit SecondDerivativesData(const Model& model);
  ~SecondDerivativesData();
  SecondDerivativesData(SecondDerivativesData&&) noexcept;
  SecondDerivativesData& operator=(SecondDerivativesData&&) noexcept;

  /// d phi / dx (3N): rows 0..N-1 q, N..2N-1 qd, 2N..3N-1 qdd; equal to the weighted sum of
  /// the rows of computeInverseDynamicsDerivatives() (dtau_dq | dtau_dqd | dtau_dqdd, dW...).
  Eigen::VectorXd gradient;
  /// d^2 phi / dx^2 (3N x 3N), blocks in the order of x. The q-q and qd-qd blocks are
  /// computed whole (symmetric to rounding); the q-qd block is the qd-q block transposed, the
  /// qdd columns are the qdd rows mirrored, and the qdd-qd and qdd-qdd blocks are exactly zero
  /// (tau and W are linear in qdd, quadratic in qd).
  Eigen::MatrixXd hessian;

  std::unique_ptr<detail::SecondOrderWorkspace> work;  ///< implementation detail
};

/// Fills second.gradient and second.hessian at (q, qd, qdd) for the weights @p tauWeights
/// (lambda, N; [1/(N m) | 1/N] times the unit of phi) and, for every joint wrenchJoints[k],
/// @p wrenchWeights(6k .. 6k+5) (mu_k, weights of data.wrench's (fx, fy, fz, mx, my, mz)); a
/// joint listed twice has its weights added. Exact: forward-mode differentiation, in the q
/// directions, of the analytic gradient of phi (the contraction of the first-derivative
/// recursion of derivatives.hpp), and that gradient's qd part, linear in qd, at unit qd. Terms
/// no non-zero weight reaches are skipped, so sparse weights (one torque row) cost less.
/// Reads only the constants of @p data; allocation-free.
/// @throws pemo::InputError on a size mismatch or a joint index out of range.
void computeInverseDynamicsSecondDerivatives(
    const Model& model, const Data& data, SecondDerivativesData& second,
    const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
    const Eigen::Ref<const Eigen::VectorXd>& qdd,
    const Eigen::Ref<const Eigen::VectorXd>& tauWeights, const std::vector<int>& wrenchJoints,
    const Eigen::Ref<const Eigen::VectorXd>& wrenchWeights);

}  // namespace pemo::multibody
