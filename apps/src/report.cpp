#include "report.hpp"

#include <cstdio>
#include <sstream>

#include "pemo/core/version.hpp"

namespace pemo::app {
namespace {

std::string fixed(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

}  // namespace

std::string paperReport(const std::vector<PaperRun>& runs,
                        const std::vector<ClaimVerdict>& verdicts) {
  std::ostringstream s;
  s << "# The paper's three studies, reproduced by pemo " << PEMO_VERSION_STRING << "\n\n"
    << "Each task of `examples/humanoid_arm/` solved with each backend; every number is "
       "measured on the dense verification grid of the solution. Normalized peaks are "
       "max |τ|/τ_max and max |q̇|/q̇_max; a limit is *active* at >= "
    << kActiveFraction << " of it (position: away from the start and goal).\n\n";

  s << "| task | backend | status | t_f [s] | objective | iterations | solve time [s] | "
       "worst violation | peak \\|f\\| [N] | peak \\|m\\| [N m] | limits active |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& run : runs) {
    s << "| [" << run.task << "](" << run.folder << "/summary.json) | " << run.backend << " | "
      << run.status << (run.success ? "" : " (FAILED)") << " | " << fixed("%.4f", run.finalTime)
      << " | " << fixed("%.6g", run.objective) << " | " << run.iterations << " | "
      << fixed("%.3f", run.solveTime) << " | " << fixed("%.2e", run.worstViolation) << " | "
      << fixed("%.1f", run.metrics.peakForce) << " | " << fixed("%.1f", run.metrics.peakMoment)
      << " | " << run.metrics.activeLimits() << " |\n";
  }

  s << "\n## Claims\n\n";
  for (const auto& v : verdicts)
    s << "- **" << (v.pass ? "PASS" : "FAIL") << "** [" << v.backend << "] " << v.claim << " — "
      << v.evidence << "\n";
  s << "\nThe paper publishes no masses or inertias; the claims are judged on the arm assumed in "
       "pemo's docs/humanoid-arm.md, which also says why the vertical-torque optimum depends "
       "on the start.\n";

  s << "\n## Figures\n\n"
    << "Each figure is drawn by gnuplot from the run's `trajectory.csv`; its script (`.gp`) is "
       "next to it.\n";
  for (const auto& run : runs) {
    s << "\n### " << run.task << " — " << run.backend << "\n\n";
    if (run.figures.empty())
      s << "(no figures were drawn; see the .gp scripts in " << run.folder << "/figures)\n";
    for (const auto& figure : run.figures)
      s << "![" << run.task << " " << run.backend << " " << figure << "](" << run.folder
        << "/figures/" << figure << ")\n";
  }
  return s.str();
}

}  // namespace pemo::app
