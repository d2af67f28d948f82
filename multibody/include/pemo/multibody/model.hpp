#pragma once
/// @file model.hpp
/// Immutable multibody model in subsystem form (Bremer's Projection Equation).
/// One subsystem = one movable joint + the rigid subtree attached to its child link + the
/// joint's actuator (rotor). Filled by loadUrdf() or built in code; read by the algorithms.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <limits>
#include <map>
#include <string>
#include <vector>

#include "pemo/core/eigen_abi.hpp"

namespace pemo::multibody {

/// Kind of a movable joint. URDF `continuous` is Revolute with Joint::continuous = true.
enum class JointType { Revolute, Prismatic };

/// Drive of a joint: a rotor on the joint's parent body at the joint origin, spinning about
/// the joint axis at gearRatio * qd relative to the parent.
struct Actuator {
  double rotorInertia = 0.0;  ///< J_r [kg m^2], axial, about the joint axis
  double gearRatio = 1.0;     ///< i [-]: rotor angle = i * q relative to the parent
};

/// Joint limits; absent values are +-infinity.
struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();    ///< [rad] or [m]
  double upper = std::numeric_limits<double>::infinity();     ///< [rad] or [m]
  double velocity = std::numeric_limits<double>::infinity();  ///< [rad/s] or [m/s]
  double effort = std::numeric_limits<double>::infinity();    ///< [N m] or [N]
};

/// Rigid body of a subsystem: the child link and everything rigidly attached to it.
struct Body {
  double mass = 0.0;                                  ///< [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< [m], in the subsystem frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< [kg m^2] about the COM, subsystem axes
};

/// One subsystem: a movable joint with its rigid subtree and actuator.
struct Joint {
  std::string name, parentLink, childLink;
  JointType type = JointType::Revolute;
  bool continuous = false;
  int parent = -1;  ///< index of the parent joint in Model::joints, -1 = fixed root
  /// Joint frame before motion, in the parent subsystem frame (root frame if parent = -1);
  /// fixed and locked joints in between are already composed into it.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit vector, in the joint frame
  Body body;
  Actuator actuator;
  JointLimits limits;
};

/// A frame fixed to one body of the model: a link frame, or a tool frame or point on it.
struct BodyFrame {
  int body = -1;  ///< joint whose subsystem carries the frame; -1 = fixed to the root
  /// The frame in that subsystem frame (in the root frame for body -1) [m].
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
};

/// A URDF link and where it sits on the model (held joints at their Model::locked values).
struct Link {
  std::string name;
  BodyFrame frame;
};

/// Immutable model. Subsystem frame of joint n = its child link frame
/// = origin * motion(q_n) (rotation about axis by q, or translation axis * q).
struct Model {
  std::string source;                        ///< file the model came from (for messages)
  std::string rootLink;                      ///< name of the root link
  std::vector<Joint> joints;                 ///< depth-first URDF order, parents before children
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< [m/s^2], in the root frame
  std::map<std::string, double> locked;      ///< joints held fixed, and their values
  std::vector<Link> links;  ///< every URDF link, depth-first (empty for a model built in code)

  /// Number of generalized coordinates (= joints.size()).
  int nq() const { return static_cast<int>(joints.size()); }
  /// Index of the joint called @p name; throws pemo::InputError naming the model otherwise.
  int jointIndex(const std::string& name) const;
  /// The frame of the link called @p name; throws pemo::InputError naming the model otherwise.
  const BodyFrame& linkFrame(const std::string& name) const;
  /// Joint names in model order.
  std::vector<std::string> jointNames() const;
};

}  // namespace pemo::multibody
