#pragma once

/// @file refinement_row.hpp
/// A constraint row that refinement adds to the point-to-point problem.

#include "pemo/tasks/verification.hpp"

namespace pemo::tasks {

/// A constraint row added by refinement: one limit of one joint at a normalized time in (0, 1).
/// Rows of a kind the spec does not sample (e.g. velocity when its hull bounds it) are ignored.
struct RefinementRow {
  double tau = 0.0;
  LimitKind kind = LimitKind::Torque;
  int joint = 0;
};

}  // namespace pemo::tasks
