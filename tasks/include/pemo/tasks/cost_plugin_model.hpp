#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/multibody/model.hpp"

namespace pemo::tasks {

/// What pemo tells a cost plugin about the model when creating it (cost_abi.h's
/// pemo_cost_model_info, in C++ types).
struct CostModelInfo {
  std::vector<std::string> jointNames;         ///< model joint order
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};    ///< [m/s^2], root frame
  std::vector<Eigen::Matrix3d> jointRotation;  ///< pre-motion frame in root, at q = 0
  std::vector<bool> jointFrameFixed;           ///< true: parent is the fixed root
  std::vector<std::string> linkNames;          ///< URDF links a cost may ask the kinematics of
  /// The joint limits in force, model joint order, ±inf where none: [rad | m], [rad/s | m/s],
  /// [N m | N]. Every sample carries them (ABI 2).
  Eigen::VectorXd positionLower, positionUpper, velocity, effort;

  int nq() const { return static_cast<int>(jointNames.size()); }
};

struct LimitSet;

/// The cost's view of @p model: names (of joints and links), gravity, each joint's pre-motion
/// frame orientation composed along the chain at q = 0 (exact for every q where the parent is
/// the root), and @p limits (a problem's, after its `limits:` overrides) or, when null, the
/// URDF's.
CostModelInfo costModelInfo(const multibody::Model& model, const LimitSet* limits = nullptr);

}  // namespace pemo::tasks
