#pragma once
// The task-space keys of a problem file: a link pose (`goal: {link: ..., position: ...}`, and
// the same for `start`) and the inverse kinematics that turns it into joint values, and the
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

/// The `start` and `goal` entries into @p spec (its limits read already): joint values, or a
/// link pose whose joint values come from inverse kinematics from the entry's `guess` (for the
/// start: else the joint goal, or the middle of the joint ranges when the goal is a pose too;
/// for the goal: else the start). A start pose is held exactly at those joint values, a goal
/// pose becomes the pose rows at t_f. @throws InputError naming the key.
void readEnds(const YamlView& start, const YamlView& goal, const multibody::Model& model,
              TaskSpec& spec);

/// The `via_points` list: link poses {link, point, position, orientation, tolerance, time} or
/// joint values {q: {joint: value, ...}, tolerance, time} (any subset of the joints). Without a
/// `time` the time is free, its guess evenly spaced between the neighbours' (ViaPoint::freeTime).
/// Each also becomes a support point of the initial guess at its (initial) time, a pose's joint
/// values from inverse kinematics (from the straight line between @p start and @p goal there), the
/// joints a joint via point leaves free on that line. @throws InputError naming the entry.
std::vector<ViaPoint> readViaPoints(const YamlView& v, const multibody::Model& model,
                                    const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                    const LimitSet& limits, std::vector<SupportPoint>& supports);

/// The `workspace` list: {link, point, plane: {point, normal}} or {link, point, box: {min,
/// max}}; @p start must keep every bound. @throws InputError naming the entry.
std::vector<WorkspaceBound> readWorkspace(const YamlView& v, const multibody::Model& model,
                                          const Eigen::VectorXd& start);

}  // namespace pemo::tasks::detail
