#pragma once
// Random multibody test inputs: trees built directly as Models, random URDF text (with fixed
// joints and rotated inertial frames, for the loader), and random states.

#include <Eigen/Core>

#include <random>
#include <string>

#include "pemo/multibody/model.hpp"

namespace pemo::multibody::test {

struct RandomTreeOptions {
  int joints = 6;
  bool prismatic = true;  ///< allow prismatic joints
  bool rotors = true;     ///< give some joints a rotor (inertia, gear ratio)
  bool chain = false;     ///< every joint's parent is the previous one
};

/// A random tree: revolute/continuous/prismatic joints, axes not aligned with frame axes,
/// rotated origins, valid inertias with rotated principal axes.
Model randomModel(std::mt19937& rng, const RandomTreeOptions& options);

/// Random URDF text of a tree with `movable` revolute/continuous/prismatic joints and some
/// fixed joints in between (and at the root), rpy origins, rotated inertial frames.
std::string randomUrdf(std::mt19937& rng, int movable);

/// Uniform random vector in [-scale, scale]^n.
Eigen::VectorXd randomVector(std::mt19937& rng, int n, double scale);

}  // namespace pemo::multibody::test
