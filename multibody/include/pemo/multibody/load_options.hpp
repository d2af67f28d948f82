#pragma once
/// @file load_options.hpp
/// What the caller decides when turning a URDF into a Model: which joints move, where the
/// others are held, gravity, and drive data that the file lacks or gets wrong.

#include <Eigen/Core>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/core/log.hpp"
#include "pemo/multibody/model.hpp"

namespace pemo::multibody {

/// How the caller's user locks a joint, for the error that asks for it.
enum class LockSyntax {
  CommandLine,  ///< `--lock joint=value,...` (pemo dynamics, pemo inspect)
  ProblemFile,  ///< the problem file's `model.locked: {joint: value}` (pemo solve)
};

/// Options of loadUrdf(). Every joint name given here must be a movable joint of the file.
struct LoadOptions {
  /// Joints that stay movable, in any order (the model keeps URDF tree order). Empty = every
  /// movable joint that is not in `locked`. Movable joints neither active nor locked are held
  /// at 0, or at the nearer limit when 0 is outside [lower, upper].
  std::vector<std::string> activeJoints;
  /// Joints held fixed at a value [rad] or [m]; the value must lie within the joint's limits.
  std::map<std::string, double> locked;
  /// Gravity [m/s^2] in the root link frame; default (0, 0, -9.81).
  std::optional<Eigen::Vector3d> gravity;
  /// Per-joint drive data replacing what the URDF's transmissions say (whole struct).
  std::map<std::string, Actuator> actuators;
  /// Set when the model will be optimized: every active joint then needs effort > 0 and
  /// velocity > 0 (lower <= upper is always required). Off, a file with placeholder zero
  /// limits (common in exported URDFs) still loads for dynamics and inspection.
  bool requireLimits = false;
  /// Off, moving bodies whose inertia breaks the triangle inequality are accepted (positive
  /// definiteness is still required). Some published URDFs have such typos (romeo's right
  /// arm); comparisons with other libraries may need them, optimization should not.
  bool requirePhysicalInertia = true;
  /// Receives warnings about data the loader ignores (transmissions of joints the file does
  /// not have, e.g. in a cut-out arm, or of fixed joints; coupled transmissions). May be null.
  Log* log = nullptr;
  /// Named in the error about unlocked mimic joints.
  LockSyntax lockSyntax = LockSyntax::CommandLine;
};

}  // namespace pemo::multibody
