#pragma once
// Motion of a joint frame by q (URDF semantics): the child link frame relative to the joint's
// origin frame is a rotation about the axis (revolute) or a translation along it (prismatic).

#include <Eigen/Geometry>

#include "pemo/multibody/model.hpp"

namespace pemo::multibody::detail {

inline Eigen::Matrix3d motionRotation(const Joint& joint, double q) {
  if (joint.type == JointType::Revolute) return Eigen::AngleAxisd(q, joint.axis).toRotationMatrix();
  return Eigen::Matrix3d::Identity();
}

inline Eigen::Vector3d motionTranslation(const Joint& joint, double q) {
  if (joint.type == JointType::Prismatic) return joint.axis * q;
  return Eigen::Vector3d::Zero();
}

}  // namespace pemo::multibody::detail
