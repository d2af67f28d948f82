#pragma once

/// @file figures.hpp
/// The figures of a solution, as gnuplot scripts kept next to their SVGs so users can restyle
/// them, and the runner that renders any such script.

#include <string>
#include <vector>

#include "pemo/core/log.hpp"
#include "pemo/tasks/task_spec.hpp"

namespace pemo::app {

/// A gnuplot script that writes `<stem>.svg` (or the file named by the gnuplot variable
/// `outfile`, which the runner sets to write atomically).
struct FigureScript {
  std::string stem;    ///< file name without extension, e.g. "torque_normalized"
  std::string script;  ///< gnuplot source
};

/// The figures of one solution read from `csvPath` (relative to the figure folder):
/// normalized torques and velocities with the ±1 limit lines (paper Figs. 4, 6, 8), forces and
/// moments of `wrenchJoint`'s wrench (Figs. 5, 7, 9), joint angles with their limits. Joints
/// whose limit of a kind is infinite are left out of that kind's normalized plot.
std::vector<FigureScript> solutionFigures(const std::vector<std::string>& joints,
                                          const tasks::LimitSet& limits,
                                          const std::string& wrenchJoint,
                                          const std::string& csvPath = "../trajectory.csv");

/// The Dolan-Moré performance profile of `solvers` read from `csvPath` (columns tau and one
/// per solver, see performanceProfileCsv()).
FigureScript performanceProfileFigure(const std::vector<std::string>& solvers,
                                      const std::string& csvPath);

/// Writes every script as `<dir>/<stem>.gp` and runs gnuplot on it from `dir` (the executable
/// is `gnuplot`, or $PEMO_GNUPLOT). Returns the paths of the SVGs made. A missing or failing
/// gnuplot is a warning, never an error: the scripts stay for the user to run.
std::vector<std::string> renderFigures(const std::string& dir,
                                       const std::vector<FigureScript>& figures, Log& log);

/// `text` as a single-quoted gnuplot string literal.
std::string gnuplotString(const std::string& text);

}  // namespace pemo::app
