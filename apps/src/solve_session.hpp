#pragma once

/// @file solve_session.hpp
/// The steps `pemo solve`, `pemo paper` and `pemo bench` share: load a problem with the
/// user's plugin paths, solve it with progress lines, write its output folder.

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
/// violation, elapsed time) every `every` iterations through log.progress.
solvers::SolverOptions progressOptions(const tasks::Task& task, Log& log, int every);

/// Number of points of the dense output grid: verify.density * (samples - 1) + 1.
int denseGridPoints(const tasks::TaskSpec& spec);

/// What writeSolveOutputs() wrote.
struct SolveOutputs {
  std::string dir;
  std::vector<std::string> files;    ///< every file written, figures included
  std::vector<std::string> figures;  ///< SVG file names in dir/figures
  tasks::SolutionSamples samples;    ///< the dense grid written to trajectory.csv
};

/// Creates `dir` and `dir/figures` and writes summary.json, trajectory.csv, animation.html, the
/// gnuplot scripts and the SVGs gnuplot made from them, each file atomically.
/// @throws pemo::InputError when the folder cannot be created or written.
SolveOutputs writeSolveOutputs(const std::string& dir, const tasks::Task& task,
                               const tasks::TaskResult& result, Log& log);

/// The closing lines of `pemo solve`: status, t_f, objective, iterations, time, worst
/// violation and the files written.
std::string solveSummaryText(const tasks::Task& task, const tasks::TaskResult& result,
                             const SolveOutputs& outputs);

}  // namespace pemo::app
