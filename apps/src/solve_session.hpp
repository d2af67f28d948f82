#pragma once

/// @file solve_session.hpp
/// The steps `pemo solve`, `pemo paper` and `pemo bench` share: load a problem with the
/// user's plugin paths, solve it with progress lines, write its output folder.

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "commands.hpp"
#include "pemo/tasks/solution_samples.hpp"
#include "pemo/tasks/task.hpp"

namespace pemo::app {

/// tasks::loadTask with --plugin-path folders searched first.
tasks::Task loadProblem(const std::string& path, const std::vector<std::string>& overrides,
                        const Context& ctx);

/// The task's solver options plus, when `every` > 0, a progress line (iteration, objective,
/// violation, elapsed time) every `every` iterations through log.progress. The callback stops
/// the solve at the first iteration after a SIGINT/SIGTERM (run_control.hpp).
solvers::SolverOptions progressOptions(const tasks::Task& task, Log& log, int every);

/// After a solve that the callback stopped for a signal: status Interrupted, and a message
/// naming the signal. Leaves any other result as it is.
void markInterrupted(tasks::TaskResult& result);

/// Number of points of the dense output grid: verify.density * (samples - 1) + 1.
int denseGridPoints(const tasks::TaskSpec& spec);

/// One file of a result: its path relative to the result folder and its content.
struct OutputFile {
  std::string name;
  std::string content;
};

/// What writeSolveOutputs() wrote.
struct SolveOutputs {
  std::string dir;
  std::string runId;                        ///< in summary.json and result.manifest
  std::vector<std::string> files;           ///< every file written, figures included
  std::vector<std::string> figures;         ///< SVG file names in dir/figures
  std::vector<std::string> missingFigures;  ///< stems of figures gnuplot did not draw
  tasks::SolutionSamples samples;           ///< the dense grid written to trajectory.csv
};

/// Writes the result folder `dir` as one unit (pemo::ResultStage: staged beside it, swapped in,
/// under its lock): trajectory.csv, animation.html, the gnuplot scripts and the SVGs gnuplot draws
/// from them by `figureDeadline` (runElapsed() seconds; infinite: within 60 s), then summary.json
/// (with the run id and the figures drawn and missing), then result.manifest. A signal that arrives
/// while it writes (and not before) abandons the new result: `dir` keeps the previous one.
/// @throws pemo::IoError naming the file that cannot be written; InterruptedWrite.
/// `committing` (when set) is called with true before the staged result is renamed into place
/// and with false after: the wall-time watchdog must not end the process in between.
SolveOutputs writeSolveOutputs(const std::string& dir, const tasks::Task& task,
                               const tasks::TaskResult& result, Log& log,
                               double figureDeadline = std::numeric_limits<double>::infinity(),
                               const std::function<void(bool)>& committing = {});

/// The closing lines of `pemo solve`: status, t_f, objective, iterations, time, worst
/// violation and the files written.
std::string solveSummaryText(const tasks::Task& task, const tasks::TaskResult& result,
                             const SolveOutputs& outputs);

}  // namespace pemo::app
