#pragma once
/// @file urdf_visuals.hpp
/// The visual geometry of a URDF, attached to the subsystems of a Model built from it: what a
/// viewer needs to draw the robot at any q from Data::framePose alone.

#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/multibody/model.hpp"

namespace pemo::multibody {

/// Kind of a URDF `<geometry>`.
enum class ShapeType { Box, Cylinder, Sphere, Mesh };

/// One `<visual>` element.
struct VisualShape {
  ShapeType type = ShapeType::Box;
  /// Box: edge lengths; cylinder: (radius, radius, length), axis z; sphere: (r, r, r) [m];
  /// mesh: the scale per axis [-].
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  std::string mesh;  ///< mesh file name as the URDF writes it (package://, file:// or a path)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< shape frame in the link frame
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};                ///< colour; grey when none is given
};

/// One URDF link and where it sits on the model.
struct LinkVisual {
  std::string link;
  /// Model joint whose subsystem carries the link (its child link frame is framePose[body]);
  /// -1 for links fixed to the root.
  int body = -1;
  /// Link frame in that subsystem frame, held joints at their Model::locked values.
  Eigen::Isometry3d bodyFromLink = Eigen::Isometry3d::Identity();
  std::vector<VisualShape> shapes;
  /// Origins of the joints to the link's children [m], in the link frame: where a stick figure
  /// of the link ends.
  std::vector<Eigen::Vector3d> childOrigins;
  Eigen::Vector3d centerOfMass = Eigen::Vector3d::Zero();  ///< [m], link frame; 0 without mass
};

/// The links of the URDF at @p path, in depth-first order, for @p model (loaded from that
/// file, with any active and locked joints).
/// @throws pemo::InputError unreadable file, or a model joint the file does not have.
/// @throws pemo::ModelError the file is not a URDF.
std::vector<LinkVisual> loadUrdfVisuals(const std::string& path, const Model& model);

}  // namespace pemo::multibody
