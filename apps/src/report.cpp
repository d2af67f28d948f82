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

const char* holdsWord(bool holds) {
  return holds ? "holds" : "does not hold";
}

std::string paperReport(const PaperFindings& f) {
  std::ostringstream s;
  s << "# The paper's three studies, reproduced by pemo " << PEMO_VERSION_STRING << "\n\n"
    << "Each task of `examples/humanoid_arm/` solved with each backend from " << f.starts
    << " starts (the paper's initial guess and " << f.starts - 1
    << " guesses perturbed by Gaussian noise of " << fixed("%.3g", f.perturbation)
    << " rad on the free control points, seeds 1 to " << f.starts - 1
    << "); each backend's best certified start is shown, and every claim is judged on the best "
       "optimum over both backends. Every number is measured on the dense verification grid of "
       "the solution. Normalized peaks are max |τ|/τ_max and max |q̇|/q̇_max; a limit is "
       "*active* at >= "
    << kActiveFraction << " of it (position: away from the start and goal).\n\n";

  s << "| task | backend | status | t_f [s] | objective | iterations | solve time [s] | "
       "worst violation | peak \\|f\\| [N] | peak \\|m\\| [N m] | limits active | start |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& run : f.runs) {
    bool chosen = false;
    for (const auto& b : f.best)
      chosen = chosen || (b.task == run.task && b.chosenFrom == run.backend && b.success);
    s << "| [" << run.task << "](" << run.folder << "/summary.json) | " << run.backend
      << (chosen ? " (best)" : "") << " | " << run.status << (run.success ? "" : " (FAILED)")
      << " | " << fixed("%.4f", run.finalTime) << " | " << fixed("%.6g", run.objective) << " | "
      << run.iterations << " | " << fixed("%.3f", run.solveTime) << " | "
      << fixed("%.2e", run.worstViolation) << " | " << fixed("%.1f", run.metrics.peakForce) << " | "
      << fixed("%.1f", run.metrics.peakMoment) << " | " << run.metrics.activeLimits() << " | "
      << run.bestStart << " |\n";
  }
  for (const auto& b : f.best)
    if (b.task == kTimeOptimal)
      s << "\nTime-optimal t_f: " << fixed("%.4f", b.finalTime) << " s (best, " << b.chosenFrom
        << ") against the paper's " << kPaperTimeOptimalFinalTime << " s.\n";

  s << "\n## Every start\n\nObjective of each start (0 is the paper's guess); a start that did "
       "not end in a certified optimum shows its status.\n\n| task | backend |";
  for (int k = 0; k < f.starts; ++k) s << " " << k << " |";
  s << "\n|---|---|";
  for (int k = 0; k < f.starts; ++k) s << "---|";
  s << "\n";
  for (const auto& run : f.runs) {
    s << "| " << run.task << " | " << run.backend << " |";
    for (const auto& start : run.starts)
      s << " " << (start.success ? fixed("%.6g", start.objective) : start.status)
        << (start.index == run.bestStart && run.success ? " (best)" : "") << " |";
    s << "\n";
  }

  s << "\n## Claims\n\nJudged on the best optimum of each task over both backends; below each, "
       "whether it also holds on each backend's own best.\n\n";
  for (const auto& v : f.verdicts) {
    const PaperRun* source = nullptr;
    for (const auto& b : f.best)
      if (b.task == v.task) source = &b;
    s << "- **" << (v.pass ? "PASS" : "FAIL") << "** " << v.claim << " — " << v.evidence;
    if (source && source->success)
      s << " (" << source->chosenFrom << ", start " << source->bestStart << ")";
    s << "\n";
    for (const auto& b : f.backendVerdicts)
      if (b.claim == v.claim)
        s << "  - " << b.backend << ": " << holdsWord(b.pass) << " — " << b.evidence << "\n";
  }
  s << "\nThe paper publishes no masses or inertias; the claims are judged on the arm assumed and "
       "calibrated in pemo's docs/humanoid-arm.md.\n";

  s << "\n## Figures\n\n"
    << "Each figure is drawn by gnuplot from the run's `trajectory.csv`; its script (`.gp`) is "
       "next to it.\n";
  for (const auto& run : f.runs) {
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
