#include "pemo/multibody/frame_kinematics.hpp"

#include <pemo/core/error.hpp>

#include <algorithm>
#include <string>

#include "check.hpp"
#include "joint_motion.hpp"

// Spatial vectors at the root origin make every q-derivative a Lie bracket: moving q_l turns
// everything beyond joint l rigidly about joint l's screw s_l, so any spatial quantity X
// carried by that part changes by s_l x X. With V_l, A_l the velocity and acceleration of
// joint l's child body and V, A those of the frame's body:
//   dV/dq_l   = s_l x (V - V_l)
//   dA/dq_l   = s_l x (A - A_l - V_l x (V - V_l)) + V_l x (s_l x (V - V_l))
//   dA/dqd_l  = s_l x (V - V_l) + V_l x s_l
// and the frame origin's point quantities follow from v_p = v + w x p,
// a_p = a + dw x p + w x v_p.

namespace pemo::multibody {

namespace {

using Vec3 = Eigen::Vector3d;

// Motion cross product of spatial vectors stored (linear, angular).
Vector6d cross(const Vector6d& x, const Vector6d& y) {
  Vector6d r;
  r.head<3>() = x.tail<3>().cross(y.head<3>()) + x.head<3>().cross(y.tail<3>());
  r.tail<3>() = x.tail<3>().cross(y.tail<3>());
  return r;
}

// Linear velocity at point p of a spatial motion given at the root origin.
Vec3 atPoint(const Vector6d& m, const Vec3& p) {
  return m.head<3>() + m.tail<3>().cross(p);
}

enum class Level { Jacobian, Motion, Derivatives };

void checkFrame(const Model& model, const Data& data, const BodyFrame& frame,
                const FrameKinematics& out, const char* function) {
  detail::checkData(model, data, function);
  if (frame.body < -1 || frame.body >= model.nq()) {
    throw InputError(std::string(function) + ": body " + std::to_string(frame.body) +
                     " is not a joint of the model (" + std::to_string(model.nq()) + " joints)");
  }
  if (out.jacobian.cols() != model.nq()) {
    throw InputError(std::string(function) + ": FrameKinematics was made for a model with " +
                     std::to_string(out.jacobian.cols()) + " joints, this one has " +
                     std::to_string(model.nq()));
  }
}

// The joints from the root down to the frame's body (parents precede children in the model).
void findPath(const Model& model, int body, std::vector<int>& path) {
  path.clear();
  for (int j = body; j >= 0; j = model.joints[j].parent) path.push_back(j);
  std::reverse(path.begin(), path.end());
}

void compute(const Model& model, Data& data, const BodyFrame& frame,
             const Eigen::Ref<const Eigen::VectorXd>& q,
             const Eigen::Ref<const Eigen::VectorXd>* qd,
             const Eigen::Ref<const Eigen::VectorXd>* qdd, FrameKinematics& out, Level level) {
  findPath(model, frame.body, out.path);
  Vector6d v = Vector6d::Zero(), a = Vector6d::Zero();
  for (const int l : out.path) {
    detail::updateFramePose(model, data, l, q[l]);
    const Joint& joint = model.joints[l];
    const Eigen::Isometry3d& jf = data.jointFramePose[l];
    const Vec3 z = jf.linear() * joint.axis;
    auto s = out.screw.col(l);
    if (joint.type == JointType::Revolute) {
      s << jf.translation().cross(z), z;
    } else {
      s << z, Vec3::Zero();
    }
    if (level == Level::Jacobian) continue;
    const Vector6d sl = s;
    v += sl * (*qd)[l];
    a += sl * (*qdd)[l] + cross(v, sl) * (*qd)[l];
    out.bodyVelocity.col(l) = v;
    out.bodyAcceleration.col(l) = a;
  }
  out.pose = frame.body < 0 ? frame.placement : data.framePose[frame.body] * frame.placement;
  const Vec3 p = out.pose.translation();
  out.jacobian.setZero();
  for (const int l : out.path) {
    const Vector6d sl = out.screw.col(l);
    out.jacobian.col(l) << atPoint(sl, p), sl.tail<3>();
  }
  if (level == Level::Jacobian) return;

  const Vec3 w = v.tail<3>();
  const Vec3 vp = atPoint(v, p);
  const Vec3 dw = a.tail<3>();
  out.velocity << vp, w;
  out.acceleration << atPoint(a, p) + w.cross(vp), dw;
  if (level == Level::Motion) return;

  out.dvelocity_dq.setZero();
  out.dacceleration_dq.setZero();
  out.dacceleration_dqd.setZero();
  for (const int l : out.path) {
    const Vector6d sl = out.screw.col(l);
    const Vector6d vl = out.bodyVelocity.col(l);
    const Vector6d beyond = v - vl;  // velocity of the body relative to joint l's child body
    const Vector6d dV = cross(sl, beyond);
    const Vector6d dA =
        cross(sl, a - out.bodyAcceleration.col(l) - cross(vl, beyond)) + cross(vl, dV);
    const Vector6d dAd = dV + cross(vl, sl);
    const Vec3 jp = out.jacobian.col(l).head<3>();
    const Vec3 dvp = atPoint(dV, p) + w.cross(jp);
    out.dvelocity_dq.col(l) << dvp, dV.tail<3>();
    out.dacceleration_dq.col(l) << atPoint(dA, p) + dw.cross(jp) + dV.tail<3>().cross(vp) +
                                       w.cross(dvp),
        dA.tail<3>();
    out.dacceleration_dqd.col(l) << atPoint(dAd, p) + sl.tail<3>().cross(vp) + w.cross(jp),
        dAd.tail<3>();
  }
}

}  // namespace

FrameKinematics::FrameKinematics(const Model& model) {
  const int n = model.nq();
  jacobian = Matrix6Xd::Zero(6, n);
  dvelocity_dq = Matrix6Xd::Zero(6, n);
  dacceleration_dq = Matrix6Xd::Zero(6, n);
  dacceleration_dqd = Matrix6Xd::Zero(6, n);
  path.reserve(static_cast<std::size_t>(n));
  screw = Matrix6Xd::Zero(6, n);
  bodyVelocity = Matrix6Xd::Zero(6, n);
  bodyAcceleration = Matrix6Xd::Zero(6, n);
}

void computeFrameJacobian(const Model& model, Data& data, const BodyFrame& frame,
                          const Eigen::Ref<const Eigen::VectorXd>& q, FrameKinematics& out) {
  checkFrame(model, data, frame, out, "computeFrameJacobian");
  detail::checkVector(model, q, "q", "computeFrameJacobian");
  compute(model, data, frame, q, nullptr, nullptr, out, Level::Jacobian);
}

void computeFrameKinematics(const Model& model, Data& data, const BodyFrame& frame,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& qd,
                            const Eigen::Ref<const Eigen::VectorXd>& qdd, FrameKinematics& out) {
  checkFrame(model, data, frame, out, "computeFrameKinematics");
  detail::checkVector(model, q, "q", "computeFrameKinematics");
  detail::checkVector(model, qd, "qd", "computeFrameKinematics");
  detail::checkVector(model, qdd, "qdd", "computeFrameKinematics");
  compute(model, data, frame, q, &qd, &qdd, out, Level::Motion);
}

void computeFrameKinematicsDerivatives(const Model& model, Data& data, const BodyFrame& frame,
                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                                       const Eigen::Ref<const Eigen::VectorXd>& qdd,
                                       FrameKinematics& out) {
  const char* function = "computeFrameKinematicsDerivatives";
  checkFrame(model, data, frame, out, function);
  detail::checkVector(model, q, "q", function);
  detail::checkVector(model, qd, "qd", function);
  detail::checkVector(model, qdd, "qdd", function);
  compute(model, data, frame, q, &qd, &qdd, out, Level::Derivatives);
}

void computeFramePositionHessian(const Model& model, const FrameKinematics& kin,
                                 const Eigen::Vector3d& weight, Eigen::Ref<Eigen::MatrixXd> H) {
  const int n = model.nq();
  if (H.rows() != n || H.cols() != n || kin.jacobian.cols() != n) {
    throw InputError("computeFramePositionHessian: H is " + std::to_string(H.rows()) + " x " +
                     std::to_string(H.cols()) + ", the model has " + std::to_string(n) + " joints");
  }
  // d^2 p / dq_j dq_l = w_j x J_l for j at or above l on the path (w_j = 0 if prismatic).
  H.setZero();
  for (std::size_t i = 0; i < kin.path.size(); ++i) {
    const int j = kin.path[i];
    const Vec3 wj = kin.screw.col(j).tail<3>();
    for (std::size_t k = i; k < kin.path.size(); ++k) {
      const int l = kin.path[k];
      const Vec3 jl = kin.jacobian.col(l).head<3>();
      H(j, l) = weight.dot(wj.cross(jl));
      H(l, j) = H(j, l);
    }
  }
}

}  // namespace pemo::multibody
