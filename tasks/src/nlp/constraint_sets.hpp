#pragma once

// The registry of constraint kinds of the point-to-point NLP. A kind is one source file with
// its ConstraintSet and a make function, declared here and listed in makeConstraintSets().

#include <memory>
#include <vector>

#include "nlp/constraint_set.hpp"
#include "nlp/spline_variables.hpp"
#include "pemo/multibody/model.hpp"
#include "pemo/tasks/refinement_row.hpp"
#include "pemo/tasks/task_spec.hpp"

namespace pemo::tasks::detail {

/// What a constraint kind is built from; all of it outlives the sets.
struct ConstraintContext {
  const SplineVariables& variables;
  const TaskSpec& spec;
  const std::vector<RefinementRow>& refinement;
  const multibody::Model& model;
};

/// q_i at the interior samples (position_rows.cpp).
std::unique_ptr<ConstraintSet> makePositionRows(const ConstraintContext& context);
/// q̇_i / q̇_max,i at the interior samples (velocity_rows.cpp).
std::unique_ptr<ConstraintSet> makeVelocityRows(const ConstraintContext& context);
/// τ_i / τ_max,i at all samples (torque_rows.cpp).
std::unique_ptr<ConstraintSet> makeTorqueRows(const ConstraintContext& context);
/// The control points of q̇_i / q̇_max,i (hodograph_hull_rows.cpp).
std::unique_ptr<ConstraintSet> makeVelocityHullRows(const ConstraintContext& context);
/// The control points of q̈_i / q̈_max,i, joints with an acceleration limit (same file).
std::unique_ptr<ConstraintSet> makeAccelerationHullRows(const ConstraintContext& context);
/// The control points of the jerk q⃛_i / q⃛_max,i, joints with a jerk limit (same file).
std::unique_ptr<ConstraintSet> makeJerkHullRows(const ConstraintContext& context);

/// The goal pose residual of q(t_f) within its tolerances (goal_pose_rows.cpp).
std::unique_ptr<ConstraintSet> makeGoalPoseRows(const ConstraintContext& context);
/// q̇(t_f) = 0 (and q̈) as rows when the goal's control points are free (same file).
std::unique_ptr<ConstraintSet> makeGoalRestRows(const ConstraintContext& context);

/// Link points inside their workspace bounds at the samples (link_point_rows.cpp).
std::unique_ptr<ConstraintSet> makeWorkspaceRows(const ConstraintContext& context);

/// Via points given as link poses: the pose residual at their times (via_point_rows.cpp).
std::unique_ptr<ConstraintSet> makeViaPoseRows(const ConstraintContext& context);
/// Via points given as joint values: q_i at their times (same file).
std::unique_ptr<ConstraintSet> makeViaJointRows(const ConstraintContext& context);
/// Via points without a given time, poses and joint values: their rows at q(τ), τ a variable
/// (free_via_rows.cpp).
std::unique_ptr<ConstraintSet> makeFreeViaRows(const ConstraintContext& context);
/// Free via times in the file's order, kViaTimeGap apart (same file).
std::unique_ptr<ConstraintSet> makeViaOrderRows(const ConstraintContext& context);

/// Every kind, in the order of its rows at a sample. A kind the spec does not ask for has none.
std::vector<std::unique_ptr<ConstraintSet>> makeConstraintSets(const ConstraintContext& context);

}  // namespace pemo::tasks::detail
