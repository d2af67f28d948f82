#include "pemo/multibody/frame_kinematics.hpp"

#include <pemo/core/error.hpp>

#include <algorithm>
#include <string>

#include "check.hpp"
#include "frame_motion.hpp"
#include "joint_motion.hpp"

// Spatial vectors at the root origin make every q-derivative a Lie bracket (frame_motion.hpp
// has the algebra, shared with the second derivatives).

namespace pemo::multibody {

namespace {

using Vec3 = Eigen::Vector3d;

Vec3 atPoint(const Vector6d& m, const Vec3& p) {
  return detail::atPoint<1>(m, p);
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
    detail::stepMotion<1>(s, (*qd)[l], (*qdd)[l], v, a);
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
  detail::FrameColumns<1> columns;
  for (const int l : out.path) {
    detail::frameColumns<1>(out.screw.col(l), out.bodyVelocity.col(l), out.bodyAcceleration.col(l),
                            v, a, p, vp, out.jacobian.col(l).head<3>(), columns);
    out.dvelocity_dq.col(l) = columns.dvelocity_dq;
    out.dacceleration_dq.col(l) = columns.dacceleration_dq;
    out.dacceleration_dqd.col(l) = columns.dacceleration_dqd;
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
