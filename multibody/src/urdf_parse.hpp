#pragma once
// What the URDF loader and the visual-geometry reader share: urdfdom's parse with its error
// kept, and urdfdom's poses and joints in Eigen terms.

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <Eigen/Geometry>
#include <string>

#include "pemo/multibody/model.hpp"

namespace pemo::multibody::detail {

/// urdfdom's model of @p xml; throws pemo::ModelError carrying urdfdom's first error.
urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& xml, const std::string& source);

Eigen::Isometry3d toIsometry(const urdf::Pose& pose);

/// Revolute, continuous or prismatic (fixed, floating and planar are not).
bool isMovable(const urdf::Joint& joint);

/// Motion of a joint at q: rotation about the unit @p axis by q [rad], or translation q [m].
Eigen::Isometry3d motion(JointType type, const Eigen::Vector3d& axis, double q);

}  // namespace pemo::multibody::detail
