// The workspace bounds on the dense grid: the link point's excursion beyond each bound at every
// grid point, and its maxima between them, searched as verify() searches the joint limits.

#include <limits>

#include "peak_search.hpp"
#include "pemo/tasks/task_links.hpp"
#include "pemo/tasks/verification.hpp"
#include "workspace_margin.hpp"

namespace pemo::tasks {

void verifyWorkspace(const multibody::Model& model, const TaskSpec& spec,
                     const SolutionSamples& samples, double tolerance, Verification& v,
                     const MotionAt& at) {
  v.workspace = {"workspace", -std::numeric_limits<double>::infinity(), 0.0, -1};
  const int M = samples.numPoints();
  std::vector<TaskLink> points;
  std::vector<detail::Peak> peaks;
  Eigen::VectorXd outside(M);
  for (std::size_t b = 0; b < spec.workspace.size(); ++b) {
    const WorkspaceBound& bound = spec.workspace[b];
    points.push_back({bound.link, detail::workspaceFrame(model, bound)});
    const Eigen::Matrix3Xd p = linkPositions(model, points.back(), samples.q);
    const auto index = static_cast<int>(b);
    for (int m = 0; m < M; ++m) {
      outside[m] = -detail::workspaceMargin(bound, p.col(m));
      if (outside[m] > v.workspace.value)
        v.workspace = {"workspace", outside[m], samples.t[m], index};
    }
    detail::gridPeaks(samples.t, outside, LimitKind::Workspace, index, tolerance,
                      kWorkspaceSearchMargin, bool(at), peaks);
  }
  if (at) {
    detail::searchPeaks(
        peaks,
        [&](const SolutionSamples& x, Eigen::Index m, const detail::Peak& peak) {
          const auto b = static_cast<std::size_t>(peak.index);
          const Eigen::Vector3d p = linkPositions(model, points[b], x.q.col(m)).col(0);
          return -detail::workspaceMargin(spec.workspace[b], p);
        },
        at);
    v.peaksSearched += static_cast<int>(peaks.size());
  }
  detail::reportPeaks(
      peaks, samples.t[M - 1], tolerance, [&v](LimitKind kind) -> Violation& { return v.of(kind); },
      v.violations);
  if (v.workspace.joint < 0) v.workspace.value = 0.0;
}

}  // namespace pemo::tasks
