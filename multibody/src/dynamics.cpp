#include "pemo/multibody/dynamics.hpp"

#include <pemo/core/error.hpp>

#include <cmath>

#include "check.hpp"
#include "joint_motion.hpp"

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

// Parent axis frame -> this axis frame: y = Rz(q)^T C^T x.
Vector3d toChild(const Matrix3d& c, const Data::Subsystem& s, const Vector3d& x) {
  const Vector3d y = c.transpose() * x;
  return Vector3d(s.c * y.x() + s.s * y.y(), s.c * y.y() - s.s * y.x(), y.z());
}

// This axis frame -> parent axis frame: C Rz(q) x.
Vector3d toParent(const Matrix3d& c, const Data::Subsystem& s, const Vector3d& x) {
  return c * Vector3d(s.c * x.x() - s.s * x.y(), s.s * x.x() + s.c * x.y(), x.z());
}

// Forward pass (y_n = T_np y_p + e7 qd_n and its time derivative, evaluated in structured form
// as absolute velocities/accelerations of the subsystem frame), the per-subsystem
// Q_n^c = M_n ydd_n + G_n yd_n - Q_n (eq. 4) and the backward sum of eq. (5). Leaves the
// accumulated _nQ^c in data.sub[n].Q (axis frame of n) and tau in data.tau.
// qdd == nullptr means zero accelerations; withGravity = false drops the weight.
void projectionRecursion(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& qd, const double* qdd,
                         bool withGravity) {
  const int nq = model.nq();
  const Vector3d rootAcc = withGravity ? Vector3d(-model.gravity) : Vector3d::Zero();
  for (int n = 0; n < nq; ++n) {
    const Joint& joint = model.joints[n];
    Data::Subsystem& s = data.sub[n];
    const Matrix3d& c = data.originRotation[n];
    const double qdn = qd[n];
    const double qddn = qdd ? qdd[n] : 0.0;
    const bool revolute = joint.type == JointType::Revolute;
    s.r = data.originOffset[n];
    if (revolute) {
      ::sincos(q[n], &s.s, &s.c);
    } else {
      s.c = 1.0;
      s.s = 0.0;
      s.r += c.col(2) * q[n];
    }

    // Guidance motion (v0, wF) of the parent point at this origin, and its acceleration.
    Vector3d wF, dwF, v0, a0;
    if (joint.parent < 0) {
      wF.setZero();
      dwF.setZero();
      v0.setZero();
      a0 = toChild(c, s, rootAcc);
    } else {
      const Data::Subsystem& p = data.sub[joint.parent];
      const Vector3d wr = p.w.cross(s.r);
      wF = toChild(c, s, p.w);
      dwF = toChild(c, s, p.dw);
      v0 = toChild(c, s, p.v + wr);
      a0 = toChild(c, s, p.a + p.dw.cross(s.r) + p.w.cross(wr));
    }
    const Vector3d wFxE(wF.y(), -wF.x(), 0.0);  // wF × e with e = z
    if (revolute) {
      s.w = Vector3d(wF.x(), wF.y(), wF.z() + qdn);
      s.dw = dwF + qdn * wFxE;
      s.dw.z() += qddn;
      s.v = v0;
      s.a = a0;
    } else {
      s.w = wF;
      s.dw = dwF;
      s.v = Vector3d(v0.x(), v0.y(), v0.z() + qdn);
      s.a = a0 + 2.0 * qdn * wFxE;
      s.a.z() += qddn;
    }

    // Rigid body: d/dt of momentum about the moving origin, projected on (v0, wF, qd_n).
    const Vector3d& mc = data.mc[n];
    const Matrix3d& theta = data.inertiaOrigin[n];
    const Vector3d wmc = s.w.cross(mc);
    const Vector3d f = joint.body.mass * s.a + s.dw.cross(mc) + s.w.cross(wmc);
    Vector3d mo = theta * s.dw + s.w.cross(theta * s.w) + mc.cross(s.a);
    double qn = revolute ? mo.z() : f.z();

    // Rotor on the parent: angular momentum J_r (e.wF + i qd) e, carried along at wF.
    const Actuator& act = joint.actuator;
    if (act.rotorInertia != 0.0) {
      const double spin = wF.z() + act.gearRatio * qdn;
      Vector3d mr = (act.rotorInertia * spin) * wFxE;
      mr.z() += act.rotorInertia * (dwF.z() + act.gearRatio * qddn);
      mo += mr;
      qn += act.gearRatio * mr.z();
    }
    s.Q << f, mo, qn;
  }

  for (int n = nq - 1; n >= 0; --n) {
    const Joint& joint = model.joints[n];
    const Data::Subsystem& s = data.sub[n];
    data.tau[n] = s.Q[6];
    if (joint.parent < 0) continue;
    // _pQ^c += T_np^T _nQ^c: the wrench moved to the parent's origin and axis.
    Data::Subsystem& p = data.sub[joint.parent];
    const Matrix3d& c = data.originRotation[n];
    const Vector3d fp = toParent(c, s, s.Q.head<3>());
    const Vector3d mp = toParent(c, s, s.Q.segment<3>(3)) + s.r.cross(fp);
    p.Q.head<3>() += fp;
    p.Q.segment<3>(3) += mp;
    p.Q[6] += model.joints[joint.parent].type == JointType::Revolute ? mp.z() : fp.z();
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
  projectionRecursion(model, data, q, qd, qdd.data(), true);
}

void computeInverseDynamics(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& qd,
                            const Eigen::Ref<const Eigen::VectorXd>& qdd) {
  checkAll(model, data, q, qd, "computeInverseDynamics");
  detail::checkVector(model, qdd, "qdd", "computeInverseDynamics");
  projectionRecursion(model, data, q, qd, qdd.data(), true);
  // W_J is reported in J's frame before its motion, about J's origin: undo the joint motion
  // (A Rz(q) maps the axis frame to the joint frame).
  for (int n = 0; n < model.nq(); ++n) {
    const Joint& joint = model.joints[n];
    const Data::Subsystem& s = data.sub[n];
    const Matrix3d& a = data.axisFrame[n];
    const Vector7d& local = s.Q;
    Vector6d& w = data.wrench[n];
    w.head<3>() = toParent(a, s, local.head<3>());
    w.tail<3>() = toParent(a, s, local.segment<3>(3));
    if (joint.type == JointType::Prismatic) {
      w.tail<3>() += (joint.axis * q[n]).cross(w.head<3>().eval());
    }
    data.Qc[n] << w, local[6];
  }
}

void computeNonlinearTerms(const Model& model, Data& data,
                           const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& qd) {
  checkAll(model, data, q, qd, "computeNonlinearTerms");
  projectionRecursion(model, data, q, qd, nullptr, true);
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
