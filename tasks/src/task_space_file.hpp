#pragma once
// The task-space keys of a problem file: a link pose (`goal: {link: ..., position: ...}`) and
// the inverse kinematics that turns it into the joint goal of the initial guess, and the
// `workspace` bounds on link points.

#include <vector>

#include <Eigen/Core>

#include "pemo/multibody/model.hpp"
#include "pemo/tasks/task_spec.hpp"
#include "yaml_view.hpp"

namespace pemo::tasks::detail {

/// True when @p v is a link pose (a mapping with the key `link`), not joint values.
bool isPoseTarget(const YamlView& v);

/// {link, point, position, orientation: {rpy | quaternion}, tolerance: {position,
/// orientation}} of @p model; `guess` is left to the caller. @throws InputError naming the key.
PoseTarget readPoseTarget(const YamlView& v, const multibody::Model& model);

/// Joint values inside @p limits that reach @p target, from @p guess (inverse kinematics).
/// @throws InputError naming `v` when the pose is out of reach within the limits.
Eigen::VectorXd reachPoseTarget(const YamlView& v, const multibody::Model& model,
                                const PoseTarget& target, const Eigen::VectorXd& guess,
                                const LimitSet& limits);

/// The `via_points` list: {link, point, position, time, tolerance}; each also becomes a support
/// point of the initial guess at its time, the joint values from inverse kinematics (from the
/// straight line between @p start and @p goal there). @throws InputError naming the entry.
std::vector<ViaPoint> readViaPoints(const YamlView& v, const multibody::Model& model,
                                    const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                    const LimitSet& limits, std::vector<SupportPoint>& supports);

/// The `workspace` list: {link, point, plane: {point, normal}} or {link, point, box: {min,
/// max}}; @p start must keep every bound. @throws InputError naming the entry.
std::vector<WorkspaceBound> readWorkspace(const YamlView& v, const multibody::Model& model,
                                          const Eigen::VectorXd& start);

}  // namespace pemo::tasks::detail
