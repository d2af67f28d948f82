#pragma once
// Motion of a joint frame by q (URDF semantics): the child link frame relative to the joint's
// origin frame is a rotation about the axis (revolute) or a translation along it (prismatic).

#include <Eigen/Geometry>

#include <cmath>

#include "pemo/multibody/data.hpp"
#include "pemo/multibody/model.hpp"
#include "sincos.hpp"

namespace pemo::multibody::detail {

/// Rodrigues' formula c E + s e~ + (1 - c) e e^T with one sincos (the axis is unit).
inline Eigen::Matrix3d motionRotation(const Joint& joint, double q) {
  if (joint.type != JointType::Revolute) return Eigen::Matrix3d::Identity();
  double s, c;
  sinCos(q, &s, &c);
  const Eigen::Vector3d& e = joint.axis;
  Eigen::Matrix3d r = (1.0 - c) * e * e.transpose();
  r.diagonal().array() += c;
  r(0, 1) -= s * e.z();
  r(1, 0) += s * e.z();
  r(0, 2) += s * e.y();
  r(2, 0) -= s * e.y();
  r(1, 2) -= s * e.x();
  r(2, 1) += s * e.x();
  return r;
}

inline Eigen::Vector3d motionTranslation(const Joint& joint, double q) {
  if (joint.type == JointType::Prismatic) return joint.axis * q;
  return Eigen::Vector3d::Zero();
}

/// Root-frame poses of joint n: its frame before motion (data.jointFramePose[n]) and its child
/// link frame after moving by q_n (data.framePose[n]); the parent's pose must be current.
inline void updateFramePose(const Model& model, Data& data, int n, double qn) {
  const Joint& joint = model.joints[n];
  Eigen::Isometry3d& frame = data.jointFramePose[n];
  frame = joint.parent < 0 ? joint.origin : data.framePose[joint.parent] * joint.origin;
  Eigen::Isometry3d& pose = data.framePose[n];
  pose.linear().noalias() = frame.linear() * motionRotation(joint, qn);
  pose.translation() = frame.translation() + frame.linear() * motionTranslation(joint, qn);
}

}  // namespace pemo::multibody::detail
