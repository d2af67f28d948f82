#pragma once

/// @file trajectory_csv.hpp
/// trajectory.csv as DESIGN.md defines it: the solution and its dynamics on the dense grid.

#include <string>
#include <vector>

#include "pemo/tasks/solution_samples.hpp"

#include <Eigen/Core>

namespace pemo::app {

/// The root-frame path of a link point the task names [m], 3 x grid points.
struct LinkPath {
  std::string name;
  Eigen::Matrix3Xd position;
};

/// Column names in file order: t, q.<j>..., qd.<j>..., qdd.<j>..., tau.<j>..., then
/// wrench.<j>.fx, .fy, .fz, .mx, .my, .mz for every joint, with @p jerk then jerk.<j>... (the
/// third derivative [rad/s³ | m/s³]), then link.<l>.x, .y, .z for every link path.
std::vector<std::string> trajectoryColumns(const std::vector<std::string>& joints,
                                           const std::vector<LinkPath>& links = {},
                                           bool jerk = false);

/// The whole file: one header row, one row per sample time, SI units, every number with 17
/// significant digits so that reading it back gives the same doubles.
/// @throws pemo::InputError if `joints` does not match the sample matrices.
std::string trajectoryCsv(const tasks::SolutionSamples& samples,
                          const std::vector<std::string>& joints,
                          const std::vector<LinkPath>& links = {}, bool jerk = false);

}  // namespace pemo::app
