#include "pemo/multibody/dynamics.hpp"

#include <pemo/core/error.hpp>

#include <cmath>

#include "check.hpp"
#include "flatten.hpp"
#include "joint_motion.hpp"
#include "kernel_config.hpp"
#include "lanes_portable.hpp"
#include "sincos.hpp"
#if PEMO_HAVE_AVX2_PATH
#include "lanes_avx2.hpp"
#endif

namespace pemo::multibody {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d skew(const Vector3d& x) {
  Matrix3d s;
  s << 0, -x.z(), x.y(), x.z(), 0, -x.x(), -x.y(), x.x(), 0;
  return s;
}

// Places joint n's subsystem frame in its parent's: R_pn = R_origin * R(q), and the origin
// offset r_pn (which moves along the axis for a prismatic joint).
void placeSubsystem(const Joint& joint, double q, Data::Subsystem& s) {
  const Matrix3d& ro = joint.origin.linear();
  s.Rnp.noalias() = (ro * detail::motionRotation(joint, q)).transpose();
  s.rpn = joint.origin.translation() + ro * detail::motionTranslation(joint, q);
}

}  // namespace

// One recursion, compiled for each lane layout (recursion_kernel.inc says what it computes).
#define PEMO_KERNEL_SOURCE "recursion_kernel.inc"
#include "kernel_per_path.inc"

namespace {

template <bool withWrenches>
void inverseDynamics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd, const double* qdd) {
#if PEMO_HAVE_AVX2_PATH
  if (data.kernel == KernelPath::Avx2) {
    detail::avx2::inverseDynamicsKernel<withWrenches>(model, data, q.data(), qd.data(), qdd);
    return;
  }
#endif
  detail::portable::inverseDynamicsKernel<withWrenches>(model, data, q.data(), qd.data(), qdd);
}

void checkAll(const Model& model, const Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
              const Eigen::Ref<const Eigen::VectorXd>& qd, const char* function) {
  detail::checkData(model, data, function);
  detail::checkVector(model, q, "q", function);
  detail::checkVector(model, qd, "qd", function);
}

}  // namespace

void computeTorques(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& qd,
                    const Eigen::Ref<const Eigen::VectorXd>& qdd) {
  checkAll(model, data, q, qd, "computeTorques");
  detail::checkVector(model, qdd, "qdd", "computeTorques");
  inverseDynamics<false>(model, data, q, qd, qdd.data());
}

void computeInverseDynamics(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& qd,
                            const Eigen::Ref<const Eigen::VectorXd>& qdd) {
  checkAll(model, data, q, qd, "computeInverseDynamics");
  detail::checkVector(model, qdd, "qdd", "computeInverseDynamics");
  inverseDynamics<true>(model, data, q, qd, qdd.data());
}

void computeNonlinearTerms(const Model& model, Data& data,
                           const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& qd) {
  checkAll(model, data, q, qd, "computeNonlinearTerms");
  inverseDynamics<false>(model, data, q, qd, nullptr);
  data.nonlinear = data.tau;
}

Matrix7d subsystemMassMatrix(const Model& model, int joint) {
  if (joint < 0 || joint >= model.nq()) {
    throw InputError("subsystemMassMatrix: joint index " + std::to_string(joint) +
                     " is outside the model");
  }
  const Joint& j = model.joints[joint];
  const Body& b = j.body;
  const bool revolute = j.type == JointType::Revolute;
  // Body twist (v, w) = J_n yd_n with J_n = [E 0 e_t; 0 E e_r].
  Eigen::Matrix<double, 6, 7> jn = Eigen::Matrix<double, 6, 7>::Zero();
  jn.block<3, 3>(0, 0).setIdentity();
  jn.block<3, 3>(3, 3).setIdentity();
  jn.block<3, 1>(revolute ? 3 : 0, 6) = j.axis;
  const Vector3d mc = b.mass * b.com;
  Matrix6d body;
  body.block<3, 3>(0, 0) = b.mass * Matrix3d::Identity();
  body.block<3, 3>(0, 3) = -skew(mc);
  body.block<3, 3>(3, 0) = skew(mc);
  body.block<3, 3>(3, 3) =
      b.inertia + b.mass * (b.com.squaredNorm() * Matrix3d::Identity() - b.com * b.com.transpose());
  Matrix7d mn = jn.transpose() * body * jn;
  // Rotor: w_r = wF + i e qd, axial inertia J_r e e^T.
  Eigen::Matrix<double, 3, 7> jr = Eigen::Matrix<double, 3, 7>::Zero();
  jr.block<3, 3>(0, 3).setIdentity();
  jr.col(6) = j.actuator.gearRatio * j.axis;
  mn += jr.transpose() * (j.actuator.rotorInertia * j.axis * j.axis.transpose()) * jr;
  return mn;
}

void computeMassMatrix(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  detail::checkData(model, data, "computeMassMatrix");
  detail::checkVector(model, q, "q", "computeMassMatrix");
  const int nq = model.nq();
  data.massMatrix.setZero();
  for (int n = 0; n < nq; ++n) {
    const Joint& joint = model.joints[n];
    Data::Subsystem& s = data.sub[n];
    placeSubsystem(joint, q[n], s);
    Matrix7Xd& fn = data.Fn[n];
    // F_n = T_np F_p + e7 e_n^T, column by column (T_np of eq. 6 in structured form).
    if (joint.parent < 0) {
      fn.setZero();
    } else {
      const Joint& pj = model.joints[joint.parent];
      const Matrix7Xd& fp = data.Fn[joint.parent];
      const bool prevolute = pj.type == JointType::Revolute;
      for (int c = 0; c < nq; ++c) {
        Vector3d v = fp.col(c).head<3>();
        Vector3d w = fp.col(c).segment<3>(3);
        (prevolute ? w : v) += pj.axis * fp(6, c);
        fn.col(c).head<3>().noalias() = s.Rnp * (v + w.cross(s.rpn));
        fn.col(c).segment<3>(3).noalias() = s.Rnp * w;
        fn(6, c) = 0.0;
      }
    }
    fn(6, n) = 1.0;
    data.MnFn.noalias() = data.Mn[n] * fn;
    data.massMatrix.noalias() += fn.transpose() * data.MnFn;
  }
}

}  // namespace pemo::multibody
