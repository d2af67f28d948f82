#pragma once
// A workspace bound as rows on a link point p: each row keeps w · p within [lower, upper] (a
// plane: w its normal, [offset, inf); a box: one row per bounded axis).

#include <vector>

#include <Eigen/Core>

#include "pemo/multibody/model.hpp"
#include "pemo/tasks/task_spec.hpp"

namespace pemo::tasks::detail {

struct WorkspaceRow {
  Eigen::Vector3d w;
  double lower, upper;  ///< [m]
};

std::vector<WorkspaceRow> workspaceRows(const WorkspaceBound& bound);
/// The bound's point as a frame on its link's body.
multibody::BodyFrame workspaceFrame(const multibody::Model& model, const WorkspaceBound& bound);
/// [m] how far @p p lies inside the bound (its nearest row), negative outside.
double workspaceMargin(const WorkspaceBound& bound, const Eigen::Vector3d& p);

}  // namespace pemo::tasks::detail
