// Analytic derivatives of inverse dynamics. Everything is expressed in the root frame, where a
// change dq_j moves the whole subtree of j rigidly along its motion subspace S_j. Seen from
// that moving subtree, bodies, axes and inertias stay put and only the parent's velocity and
// acceleration appear to change, by the same c_v = v_p × S_j and c_a for every body below.
// Summing the resulting force changes over a subtree needs only composite quantities
// (inertia Ic, momentum Hc, force F and the velocity-product matrix Bc), so every entry of
// dtau/dq, dtau/dqd, dtau/dqdd costs a couple of 6-vector dot products.

#include "pemo/multibody/derivatives.hpp"

#include <pemo/core/error.hpp>

#include "check.hpp"
#include "flatten.hpp"
#include "kernel_config.hpp"
#include "lanes_portable.hpp"
#include "sincos.hpp"
#if PEMO_HAVE_AVX2_PATH
#include "lanes_avx2.hpp"
#endif

namespace pemo::multibody {

#define PEMO_KERNEL_SOURCE "derivatives_kernel.inc"
#include "kernel_per_path.inc"

void computeInverseDynamicsDerivatives(const Model& model, Data& data,
                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                                       const Eigen::Ref<const Eigen::VectorXd>& qdd,
                                       const std::vector<int>& wrenchJoints) {
  const char* fn = "computeInverseDynamicsDerivatives";
  detail::checkData(model, data, fn);
  detail::checkVector(model, q, "q", fn);
  detail::checkVector(model, qd, "qd", fn);
  detail::checkVector(model, qdd, "qdd", fn);
  if (wrenchJoints != data.wrenchJoints) data.requestWrenchDerivatives(wrenchJoints);
#if PEMO_HAVE_AVX2_PATH
  if (data.kernel == KernelPath::Avx2) {
    detail::avx2::derivativesKernel(model, data, q.data(), qd.data(), qdd.data(), wrenchJoints);
    return;
  }
#endif
  detail::portable::derivativesKernel(model, data, q.data(), qd.data(), qdd.data(), wrenchJoints);
}

}  // namespace pemo::multibody
