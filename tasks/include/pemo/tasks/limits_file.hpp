#pragma once
/// @file limits_file.hpp
/// Limits a given trajectory is checked against (`pemo verify --limits FILE`): the URDF's, with
/// the problem file's `limits:` section format on top (acceleration and jerk limits included).
/// docs/cli.md describes the file.

#include <string>

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/multibody/model.hpp"
#include "pemo/tasks/task_spec.hpp"

namespace pemo::tasks {

/// Model joint order; an infinite entry is a limit not checked.
struct CheckedLimits {
  LimitSet limits;  ///< position, velocity, effort, acceleration and jerk
};

/// The URDF `<limit>` values of @p model; no acceleration or jerk limits.
CheckedLimits modelLimits(const multibody::Model& model);

/// modelLimits() replaced, joint by joint and key by key, by the file at @p path: a YAML
/// mapping with one key `limits:` holding `{joint: {lower, upper, velocity, effort,
/// acceleration, jerk}}`, numbers as in problem files (`pi/2`).
/// @throws pemo::InputError naming the file, the line and the key.
CheckedLimits readLimitsFile(const std::string& path, const multibody::Model& model);

}  // namespace pemo::tasks
