// The workspace bounds on the dense grid: the link point's margin at every grid point, the
// worst one, and its local peaks beyond the tolerance for refinement.

#include <limits>

#include "pemo/tasks/task_links.hpp"
#include "pemo/tasks/verification.hpp"
#include "workspace_margin.hpp"

namespace pemo::tasks {

void verifyWorkspace(const multibody::Model& model, const TaskSpec& spec,
                     const SolutionSamples& samples, double tolerance, Verification& v) {
  v.workspace = {"workspace", 0.0, 0.0, -1};
  const int M = samples.numPoints();
  const double tf = samples.t[M - 1];
  double worst = -std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < spec.workspace.size(); ++b) {
    const WorkspaceBound& bound = spec.workspace[b];
    const Eigen::Matrix3Xd p =
        linkPositions(model, {bound.link, detail::workspaceFrame(model, bound)}, samples.q);
    Eigen::VectorXd outside(M);
    for (int m = 0; m < M; ++m) outside[m] = -detail::workspaceMargin(bound, p.col(m));
    const auto joint = static_cast<int>(b);
    for (int m = 0; m < M; ++m) {
      if (outside[m] > worst) {
        worst = outside[m];
        v.workspace = {"workspace", worst, samples.t[m], joint};
      }
      if (m > 0 && m + 1 < M && outside[m] > tolerance && outside[m] >= outside[m - 1] &&
          outside[m] >= outside[m + 1])
        v.violations.push_back({samples.t[m] / tf, LimitKind::Workspace, joint});
    }
  }
}

}  // namespace pemo::tasks
