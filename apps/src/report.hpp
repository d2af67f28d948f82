#pragma once

/// @file report.hpp
/// report.md of `pemo paper`: the table of runs, every start, the verdict on each claim and
/// the figures.

#include <string>
#include <vector>

#include "paper_claims.hpp"

namespace pemo::app {

/// What `pemo paper` found.
struct PaperFindings {
  std::vector<PaperRun> runs;                 ///< each task x backend: that backend's best start
  std::vector<PaperRun> best;                 ///< bestRuns(runs): what the claims are judged on
  std::vector<ClaimVerdict> verdicts;         ///< judgeClaims(best, {kBest})
  std::vector<ClaimVerdict> backendVerdicts;  ///< judgeClaims(runs, backends)
  int starts = 1;                             ///< per task and backend
  double perturbation = 0.0;                  ///< [rad] of starts 1 ..
};

/// The paper's published time-optimal final time [s], which calibrates the arm.
inline constexpr double kPaperTimeOptimalFinalTime = 0.83;

/// The Markdown report; links are relative to the report's folder.
std::string paperReport(const PaperFindings& findings);

/// "holds" / "does not hold": the word for a backend's own best, so that PASS and FAIL stay
/// the verdicts on the best optimum.
const char* holdsWord(bool holds);

}  // namespace pemo::app
