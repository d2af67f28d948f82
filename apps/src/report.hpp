#pragma once

/// @file report.hpp
/// report.md of `pemo paper`: the table of runs, their figures and the verdict on each claim.

#include <string>
#include <vector>

#include "paper_claims.hpp"

namespace pemo::app {

/// The Markdown report; links are relative to the report's folder.
std::string paperReport(const std::vector<PaperRun>& runs,
                        const std::vector<ClaimVerdict>& verdicts);

}  // namespace pemo::app
