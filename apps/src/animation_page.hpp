#pragma once

/// @file animation_page.hpp
/// animation.html: a self-contained page that plays a solution in 3D (docs/animation.md).
/// Forward kinematics is done here, at a decimated rate, so the page only interpolates poses.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "pemo/core/log.hpp"
#include "pemo/multibody/model.hpp"
#include "pemo/spline/joint_trajectory.hpp"

namespace pemo::app {

/// What the page shows.
struct AnimationInput {
  const multibody::Model& model;
  const spline::JointTrajectory& trajectory;
  Eigen::VectorXd effort;  ///< torque limits [N m | N]; the page shows |τ| / effort
  std::string urdf;        ///< the URDF the model came from (visual geometry, mesh folder)
  std::string title;
  std::vector<std::string> packageRoots;  ///< see packageRoots()
};

/// Frames per second of trajectory time stored in the page, and the most frames stored: a long
/// motion gets fewer per second, so the page stays under a few MB.
constexpr double kAnimationFrameRate = 60.0;
constexpr int kMaxAnimationFrames = 1500;

/// The page. Meshes that cannot be found or read are drawn as capsules along their link, and
/// reported through @p log as warnings.
std::string animationPage(const AnimationInput& input, Log& log);

}  // namespace pemo::app
