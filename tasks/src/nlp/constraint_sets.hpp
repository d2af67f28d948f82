#pragma once

// The registry of constraint kinds of the point-to-point NLP. A kind is one source file with
// its ConstraintSet and a make function, declared here and listed in makeConstraintSets().

#include <memory>
#include <vector>

#include "nlp/constraint_set.hpp"
#include "nlp/spline_variables.hpp"
#include "pemo/tasks/refinement_row.hpp"
#include "pemo/tasks/task_spec.hpp"

namespace pemo::tasks::detail {

/// What a constraint kind is built from; all of it outlives the sets.
struct ConstraintContext {
  const SplineVariables& variables;
  const TaskSpec& spec;
  const std::vector<RefinementRow>& refinement;
};

/// q_i at the interior samples (position_rows.cpp).
std::unique_ptr<ConstraintSet> makePositionRows(const ConstraintContext& context);
/// q̇_i / q̇_max,i at the interior samples (velocity_rows.cpp).
std::unique_ptr<ConstraintSet> makeVelocityRows(const ConstraintContext& context);
/// τ_i / τ_max,i at all samples (torque_rows.cpp).
std::unique_ptr<ConstraintSet> makeTorqueRows(const ConstraintContext& context);
/// The control points of q̇_i / q̇_max,i (velocity_hull_rows.cpp).
std::unique_ptr<ConstraintSet> makeVelocityHullRows(const ConstraintContext& context);

/// Every kind, in the order of its rows at a sample. A kind the spec does not ask for has none.
std::vector<std::unique_ptr<ConstraintSet>> makeConstraintSets(const ConstraintContext& context);

}  // namespace pemo::tasks::detail
