#include "pemo/multibody/dynamics.hpp"

#include <pemo/core/error.hpp>

#include <cmath>

#include "check.hpp"
#include "flatten.hpp"
#include "joint_motion.hpp"
#include "sincos.hpp"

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

// Rz(q)^T x and Rz(q) x: the joint motion of a revolute joint in its axis frame.
EIGEN_ALWAYS_INLINE Vector3d unturn(const Data::Subsystem& s, const Vector3d& x) {
  return Vector3d(s.c * x.x() + s.s * x.y(), s.c * x.y() - s.s * x.x(), x.z());
}
EIGEN_ALWAYS_INLINE Vector3d turn(const Data::Subsystem& s, const Vector3d& x) {
  return Vector3d(s.c * x.x() - s.s * x.y(), s.s * x.x() + s.c * x.y(), x.z());
}

// Forward pass (y_n = T_np y_p + e7 qd_n and its time derivative, evaluated in structured form
// as absolute angular velocity and accelerations of the subsystem frame) and the
// per-subsystem Q_n^c = M_n ydd_n + G_n yd_n - Q_n (eq. 4), left in data.sub[n] (axis frame).
// The origin velocity is not needed: the body terms use the absolute acceleration a, which
// the parent's (a, w, dw) give directly. qdd == nullptr means zero accelerations.
PEMO_FLATTEN void forwardPass(const Model& model, Data& data,
                              const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& qd, const double* qdd) {
  const int nq = model.nq();
  // The sines do not depend on the recursion; computing them first keeps the libm calls
  // out of the parent-to-child dependency chain.
  for (int n = 0; n < nq; ++n) {
    Data::Subsystem& s = data.sub[n];
    if (data.recursion[n].revolute) {
      detail::sinCos(q[n], &s.s, &s.c);
    } else {
      s.c = 1.0;
      s.s = 0.0;
    }
  }
  // Gravity enters as an upward acceleration of the root.
  const Vector3d rootAcc = -model.gravity;
  for (int n = 0; n < nq; ++n) {
    const Data::JointConstants& k = data.recursion[n];
    Data::Subsystem& s = data.sub[n];
    const FixedRotation& c = k.originRotation;
    const double qdn = qd[n];
    const double qddn = qdd ? qdd[n] : 0.0;
    s.r = k.originOffset;
    if (!k.revolute) s.r += c.apply(Vector3d(0.0, 0.0, q[n]));

    // Guidance motion (wF) of the parent at this origin, and its accelerations.
    Vector3d wF, dwF, a0;
    if (k.parent < 0) {
      wF.setZero();
      dwF.setZero();
      a0 = unturn(s, c.applyTransposed(rootAcc));
    } else {
      const Data::Subsystem& p = data.sub[k.parent];
      wF = unturn(s, c.applyTransposed(p.w));
      dwF = unturn(s, c.applyTransposed(p.dw));
      if (k.atParentOrigin) {
        a0 = unturn(s, c.applyTransposed(p.a));
      } else {
        const Vector3d wr = p.w.cross(s.r);
        a0 = unturn(s, c.applyTransposed(p.a + p.dw.cross(s.r) + p.w.cross(wr)));
      }
    }
    const Vector3d wFxE(wF.y(), -wF.x(), 0.0);  // wF × e with e = z
    if (k.revolute) {
      s.w = Vector3d(wF.x(), wF.y(), wF.z() + qdn);
      s.dw = dwF + qdn * wFxE;
      s.dw.z() += qddn;
      s.a = a0;
    } else {
      s.w = wF;
      s.dw = dwF;
      s.a = a0 + 2.0 * qdn * wFxE;
      s.a.z() += qddn;
    }

    // Rigid body: d/dt of momentum about the moving origin, projected on (v0, wF, qd_n).
    const Vector3d& mc = k.mc;
    const Matrix3d& theta = k.inertiaOrigin;
    s.f = k.mass * s.a + s.dw.cross(mc) + s.w.cross(s.w.cross(mc));
    s.m = theta * s.dw + s.w.cross(theta * s.w) + mc.cross(s.a);
    s.tau = k.revolute ? s.m.z() : s.f.z();

    // Rotor on the parent: angular momentum J_r (e.wF + i qd) e, carried along at wF.
    if (k.rotorInertia != 0.0) {
      const double spin = wF.z() + k.gear * qdn;
      Vector3d mr = (k.rotorInertia * spin) * wFxE;
      mr.z() += k.rotorInertia * (dwF.z() + k.gear * qddn);
      s.m += mr;
      s.tau += k.gear * mr.z();
    }
  }
}

// Backward sum of eq. (5), children first: _pQ^c += T_np^T _nQ^c. When subsystem n is
// reached its sum is complete, so tau_n and (withWrenches) W_n are read off right there; the
// joint motion Rz(q) applied to the wrench is shared by both uses.
template <bool withWrenches>
PEMO_FLATTEN void backwardPass(const Model& model, Data& data,
                               const Eigen::Ref<const Eigen::VectorXd>& q) {
  for (int n = model.nq() - 1; n >= 0; --n) {
    const Data::JointConstants& k = data.recursion[n];
    const Data::Subsystem& s = data.sub[n];
    data.tau[n] = s.tau;
    // The accumulated wrench in the joint's axis frame before its motion.
    const Vector3d f = turn(s, s.f);
    const Vector3d m = turn(s, s.m);
    if constexpr (withWrenches) {
      // W_J is taken about J's origin (a prismatic joint has moved K_n away from it by e q)
      // and resolved in J's frame: A maps the axis frame to it.
      Vector6d& w = data.wrench[n];
      w.head<3>() = k.axisFrame.apply(f);
      w.tail<3>() =
          k.axisFrame.apply(k.revolute ? m : Vector3d(m + q[n] * Vector3d(-f.y(), f.x(), 0.0)));
      data.Qc[n] << w, s.tau;
    }
    if (k.parent < 0) continue;
    Data::Subsystem& p = data.sub[k.parent];
    const Vector3d fp = k.originRotation.apply(f);
    Vector3d mp = k.originRotation.apply(m);
    if (!k.atParentOrigin) mp += s.r.cross(fp);
    p.f += fp;
    p.m += mp;
    p.tau += k.parentRevolute ? mp.z() : fp.z();
  }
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
  forwardPass(model, data, q, qd, qdd.data());
  backwardPass<false>(model, data, q);
}

void computeInverseDynamics(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& qd,
                            const Eigen::Ref<const Eigen::VectorXd>& qdd) {
  checkAll(model, data, q, qd, "computeInverseDynamics");
  detail::checkVector(model, qdd, "qdd", "computeInverseDynamics");
  forwardPass(model, data, q, qd, qdd.data());
  backwardPass<true>(model, data, q);
}

void computeNonlinearTerms(const Model& model, Data& data,
                           const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& qd) {
  checkAll(model, data, q, qd, "computeNonlinearTerms");
  forwardPass(model, data, q, qd, nullptr);
  backwardPass<false>(model, data, q);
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
