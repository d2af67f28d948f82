// Second derivatives by forward-mode differentiation of an analytic gradient.
//
// The first-derivative pass (derivatives_kernel.inc) gives every entry of dtau and dW as a
// couple of dot products of node quantities. Contracted with the weights, each column sum
// collapses to subtree and ancestor sums, so the gradient of
// phi = lambda . tau + sum_k mu_k . W_k costs O(N):
//   dphi/dq_m   = ca_m . Ybar_m + cv_m . Zbar_m + Dq_m . L_m
//   dphi/dqd_m  = 2 cv_m . Ybar_m + S_m . Zbar_m + Dv_m . L_m
//   dphi/dqdd_m = S_m . Ybar_m + Y_m . L_m
// with Ybar_m, Zbar_m = sum over m's subtree of lambda_k (Y_k, Z_k), plus (Yw_k, Zw_k) of every
// requested wrench strictly below m, and L_m = sum of lambda_a S_a over joints a strictly above
// m plus nu_k of every requested wrench at or above m. A wrench enters through nu_k, the
// root-frame motion vector with nu_k . f = mu_k . (f resolved in k's joint frame), and
// (Yw_k, Zw_k) = (Ic nu_k, Bc nu_k - nu_k x* Hc) of k's subsystem, by the symmetry of Ic, Bc.
// That gradient is written once over two scalar types: G for what depends on q only (poses,
// motion subspaces, inertias) and M for what also depends on qd. A sweep with G = M = Dual
// differentiates it along K directions of q at once: K full columns of the Hessian. By symmetry
// only the qd-qd block is missing then; dphi/dqd is linear in qd, so a sweep with G = double
// and M = K lanes evaluates it at K unit vectors of qd (no derivative arithmetic at all) and
// computes the qd entries alone (no accelerations or forces). Terms that no non-zero weight
// reaches are skipped (markWeightedTerms).

#include "pemo/multibody/second_derivatives.hpp"

#include <pemo/core/error.hpp>

#include <string>
#include <utility>  // std::declval in dual.inc

#include "check.hpp"
#include "flatten.hpp"
#include "kernel_config.hpp"
#include "lanes_portable.hpp"
#include "second_derivatives_state.hpp"
#include "sincos.hpp"
#if PEMO_HAVE_AVX2_PATH
#include "lanes_avx2.hpp"
#endif

namespace pemo::multibody {

#define PEMO_KERNEL_SOURCE "second_derivatives_kernel.inc"
#include "kernel_per_path.inc"

namespace {

/// L_j = sum of lambda_a S_a over a strictly above j plus nu_a at or above j, so it is zero
/// unless such a weight is non-zero; Ybar_j and Zbar_j sum lambda_k over j's subtree and the
/// wrenches strictly below j. A mark is exact: unmarked sums are zero, not small.
void markWeightedTerms(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       detail::SecondOrderWorkspace& w) {
  const int nq = model.nq();
  std::vector<char>& above = w.weightAbove;
  std::vector<char>& below = w.weightBelow;
  for (int j = 0; j < nq; ++j) {
    const int p = model.joints[static_cast<std::size_t>(j)].parent;
    above[j] = w.requested[j] || (p >= 0 && (above[p] || lambda[p] != 0.0));
    below[j] = lambda[j] != 0.0;
  }
  for (int j = nq - 1; j >= 0; --j) {
    const int p = model.joints[static_cast<std::size_t>(j)].parent;
    if (p >= 0 && (below[j] || w.requested[j])) below[p] = 1;
  }
}

}  // namespace

SecondDerivativesData::SecondDerivativesData(const Model& model)
    : work(std::make_unique<detail::SecondOrderWorkspace>()) {
  const int n = model.nq();
  gradient = Eigen::VectorXd::Zero(3 * n);
  hessian = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  work->qNodes.resize(n);
  work->qdNodes.resize(n);
  work->q.resize(n);
  work->qd.resize(n);
  work->g.resize(3 * n);
  work->qdLinear.resize(n);
  work->gLinear.resize(3 * n);
  work->mu.assign(n, Vector6d::Zero());
  work->requested.assign(n, 0);
  work->weightAbove.assign(n, 0);
  work->weightBelow.assign(n, 0);
}
SecondDerivativesData::~SecondDerivativesData() = default;
SecondDerivativesData::SecondDerivativesData(SecondDerivativesData&&) noexcept = default;
SecondDerivativesData& SecondDerivativesData::operator=(SecondDerivativesData&&) noexcept = default;

void computeInverseDynamicsSecondDerivatives(
    const Model& model, const Data& data, SecondDerivativesData& second,
    const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
    const Eigen::Ref<const Eigen::VectorXd>& qdd,
    const Eigen::Ref<const Eigen::VectorXd>& tauWeights, const std::vector<int>& wrenchJoints,
    const Eigen::Ref<const Eigen::VectorXd>& wrenchWeights) {
  const char* fn = "computeInverseDynamicsSecondDerivatives";
  detail::checkData(model, data, fn);
  detail::checkVector(model, q, "q", fn);
  detail::checkVector(model, qd, "qd", fn);
  detail::checkVector(model, qdd, "qdd", fn);
  detail::checkVector(model, tauWeights, "tauWeights", fn);
  const int nq = model.nq();
  if (!second.work || second.gradient.size() != 3 * nq) {
    throw InputError(std::string(fn) + ": SecondDerivativesData was made for another model (" +
                     std::to_string(second.gradient.size() / 3) + " joints, this one has " +
                     std::to_string(nq) + ")");
  }
  if (wrenchWeights.size() != 6 * static_cast<Eigen::Index>(wrenchJoints.size())) {
    throw InputError(std::string(fn) + ": 'wrenchWeights' has " +
                     std::to_string(wrenchWeights.size()) + " entries, 6 per wrench joint are " +
                     std::to_string(6 * wrenchJoints.size()));
  }
  detail::SecondOrderWorkspace& w = *second.work;
  for (int j = 0; j < nq; ++j) {
    w.mu[j].setZero();
    w.requested[j] = 0;
  }
  for (std::size_t i = 0; i < wrenchJoints.size(); ++i) {
    const int k = wrenchJoints[i];
    if (k < 0 || k >= nq) {
      throw InputError(std::string(fn) + ": wrench joint index " + std::to_string(k) +
                       " is outside [0, " + std::to_string(nq) + ")");
    }
    w.requested[k] = 1;
    w.mu[k] += wrenchWeights.segment<6>(6 * static_cast<Eigen::Index>(i));
  }
  markWeightedTerms(model, tauWeights, w);

  Eigen::MatrixXd& h = second.hessian;
#if PEMO_HAVE_AVX2_PATH
  if (data.kernel == KernelPath::Avx2) {
    detail::avx2::secondDerivativesKernel(model, data, w, q.data(), qd.data(), qdd.data(),
                                          tauWeights.data(), h, second.gradient);
  } else
#endif
  {
    detail::portable::secondDerivativesKernel(model, data, w, q.data(), qd.data(), qdd.data(),
                                              tauWeights.data(), h, second.gradient);
  }
  // The q-qd block from the qd-q one; tau and W are linear in qdd, so the qdd columns are its
  // rows, and its own block and the qdd-qd one stay zero from the construction.
  h.block(0, nq, nq, nq) = h.block(nq, 0, nq, nq).transpose();
  h.topRightCorner(2 * nq, nq) = h.bottomLeftCorner(nq, 2 * nq).transpose();
}

}  // namespace pemo::multibody
