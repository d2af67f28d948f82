#pragma once

/// @file figures.hpp
/// The figures of a solution, as gnuplot scripts kept next to their SVGs so users can restyle
/// them, and the runner that renders any such script.

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "pemo/core/log.hpp"
#include "pemo/tasks/task_links.hpp"
#include "pemo/tasks/task_spec.hpp"

namespace pemo::app {

/// A gnuplot script that writes `<stem>.svg` (or the file named by the gnuplot variable
/// `outfile`, which the runner sets to write atomically).
struct FigureScript {
  std::string stem;    ///< file name without extension, e.g. "torque_normalized"
  std::string script;  ///< gnuplot source
};

/// A joint value the motion passes through (a joint via point), marked on the joint angles.
struct JointMark {
  double time = 0.0;   ///< [s]
  int joint = 0;       ///< model index
  double value = 0.0;  ///< [rad | m]
};

/// The figures of one solution read from `csvPath` (relative to the figure folder):
/// normalized torques and velocities with the ±1 limit lines (paper Figs. 4, 6, 8), forces and
/// moments of `wrenchJoint`'s wrench (Figs. 5, 7, 9), joint angles with their limits and
/// `marks`. Joints whose limit of a kind is infinite are left out of that kind's normalized
/// plot. With `every` > 1 the curves use every `every`-th row only (figureDecimation()).
std::vector<FigureScript> solutionFigures(const std::vector<std::string>& joints,
                                          const tasks::LimitSet& limits,
                                          const std::string& wrenchJoint,
                                          const std::string& csvPath = "../trajectory.csv",
                                          int every = 1, const std::vector<JointMark>& marks = {});

/// The task-space figures of a solution, for what the task has: the path of every link point it
/// names in 3-D (`link_<link>`, trajectory.csv's link columns) with its workspace planes and
/// boxes and the start, goal and via positions set for that point, and q̈ / q̈_max of the joints
/// with an acceleration limit.
std::vector<FigureScript> taskSpaceFigures(const tasks::TaskSpec& spec,
                                           const std::vector<std::string>& joints,
                                           const std::vector<tasks::TaskLink>& links,
                                           const std::string& csvPath = "../trajectory.csv",
                                           int every = 1);

/// Row step that leaves at most kFigurePoints points per curve of a CSV with `rows` rows: an
/// SVG 900 pixels wide shows no more, and gnuplot reads the whole CSV once per curve.
int figureDecimation(int rows);
inline constexpr int kFigurePoints = 2000;

/// The Dolan-Moré performance profile of `solvers` read from `csvPath` (columns tau and one
/// per solver, see performanceProfileCsv()).
FigureScript performanceProfileFigure(const std::vector<std::string>& solvers,
                                      const std::string& csvPath);

/// Bounds of renderFigures().
struct RenderLimits {
  double timeoutSeconds = 60.0;  ///< for all figures together; gnuplot is killed after it [s]
  std::function<bool()> stop;    ///< polled while gnuplot runs; true kills it
  bool writeScripts = true;      ///< false: the caller has written `<dir>/<stem>.gp` itself
  std::string shownDir;          ///< the folder as warnings name it (empty: `dir`)
};

/// What renderFigures() drew and what not.
struct FigureRun {
  std::vector<std::string> made;     ///< paths of the SVGs drawn
  std::vector<std::string> missing;  ///< stems of the figures not drawn
  std::string reason;                ///< why not (empty when all were drawn)
  bool stopped = false;              ///< limits.stop said so while gnuplot ran
};

/// Writes every script as `<dir>/<stem>.gp` and draws them all with one gnuplot process run
/// from `dir` (the executable is `gnuplot`, or $PEMO_GNUPLOT), each SVG through a temporary
/// name; with no time left it does not start gnuplot at all. A missing, failing or slow gnuplot
/// is a warning, never an error: the scripts stay for the user to run.
FigureRun renderFigures(const std::string& dir, const std::vector<FigureScript>& figures, Log& log,
                        const RenderLimits& limits = {});

/// `text` as a single-quoted gnuplot string literal.
std::string gnuplotString(const std::string& text);

}  // namespace pemo::app
