#include "workspace_margin.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pose_error.hpp"

namespace pemo::tasks::detail {

std::vector<WorkspaceRow> workspaceRows(const WorkspaceBound& bound) {
  std::vector<WorkspaceRow> rows;
  if (!bound.box) {
    rows.push_back({bound.normal, bound.offset, std::numeric_limits<double>::infinity()});
    return rows;
  }
  for (int a = 0; a < 3; ++a)
    if (std::isfinite(bound.lower[a]) || std::isfinite(bound.upper[a]))
      rows.push_back({Eigen::Vector3d::Unit(a), bound.lower[a], bound.upper[a]});
  return rows;
}

multibody::BodyFrame workspaceFrame(const multibody::Model& model, const WorkspaceBound& bound) {
  return linkPointFrame(model, bound.link, bound.point);
}

double workspaceMargin(const WorkspaceBound& bound, const Eigen::Vector3d& p) {
  double margin = std::numeric_limits<double>::infinity();
  for (const WorkspaceRow& row : workspaceRows(bound)) {
    const double v = row.w.dot(p);
    margin = std::min({margin, v - row.lower, row.upper - v});
  }
  return margin;
}

}  // namespace pemo::tasks::detail
