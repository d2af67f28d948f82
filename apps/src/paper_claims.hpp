#pragma once

/// @file paper_claims.hpp
/// The paper's three findings about its arm (DESIGN.md §The paper's arm) as checks on solved
/// runs, one verdict per claim and backend.

#include <string>
#include <vector>

#include "pemo/tasks/task.hpp"
#include "solution_metrics.hpp"

namespace pemo::app {

/// The names of the paper's problem files, which the claims refer to.
inline constexpr const char* kTimeOptimal = "time_optimal";
inline constexpr const char* kJointLoad = "joint_load";
inline constexpr const char* kVerticalTorque = "vertical_torque";

/// Starts per task and backend of `pemo paper` (DESIGN.md §The paper's arm): the paper's guess
/// and kPaperStarts - 1 perturbed ones, seeds 1 .. kPaperStarts - 1.
inline constexpr int kPaperStarts = 8;
/// Standard deviation of their perturbation [rad].
inline constexpr double kPaperPerturbation = 0.05;

/// The backend label of the runs that bestRuns() picks.
inline constexpr const char* kBest = "best";

/// A motor limit counts as "almost inactive" below this normalized peak.
inline constexpr double kInactiveFraction = 0.9;

/// One solved (or failed) task with one backend, as the report shows it.
struct PaperRun {
  std::string task;        ///< problem name, e.g. "time_optimal"
  std::string backend;     ///< "slsqp", "ipopt"
  std::string folder;      ///< output folder relative to the report
  std::string status;      ///< solver status text
  bool success = false;    ///< solved and verified on the dense grid
  double finalTime = 0.0;  ///< [s]
  double objective = 0.0;
  int iterations = 0;
  double solveTime = 0.0;       ///< [s]
  double worstViolation = 0.0;  ///< normalized, dense grid
  SolutionMetrics metrics;
  std::vector<std::string> figures;        ///< SVG file names inside folder/figures
  std::vector<tasks::StartRecord> starts;  ///< every start of this task and backend
  int bestStart = 0;                       ///< the start this run is
  std::string chosenFrom;                  ///< for a kBest run: the backend whose run it is
};

struct ClaimVerdict {
  std::string backend;
  std::string claim;  ///< what the paper says
  bool pass = false;
  std::string evidence;  ///< the numbers that decided it
  std::string task;      ///< the task whose run decided it
};

/// Per task (in the order of first appearance), the successful run of lowest objective over
/// every backend, relabelled backend kBest with chosenFrom set; a task no backend solved keeps
/// its first run, unsuccessful (so its claims fail, saying why).
std::vector<PaperRun> bestRuns(const std::vector<PaperRun>& runs);

/// Verdicts of the three claims for each of `backends`. A claim whose runs are missing or did
/// not succeed fails, saying so.
std::vector<ClaimVerdict> judgeClaims(const std::vector<PaperRun>& runs,
                                      const std::vector<std::string>& backends);

}  // namespace pemo::app
