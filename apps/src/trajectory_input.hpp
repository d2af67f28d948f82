#pragma once

/// @file trajectory_input.hpp
/// A trajectory from another tool for `pemo verify`: a CSV of t and joint columns, or a ROS
/// trajectory_msgs/JointTrajectory as YAML. docs/cli.md lists what each may hold.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace pemo::app {

/// Points of a trajectory as given; rows are the joints in `joints` order.
struct GivenTrajectory {
  std::string file;
  std::vector<std::string> joints;
  Eigen::VectorXd t;    ///< [s], strictly increasing, at least 2
  Eigen::MatrixXd q;    ///< positions [rad | m]
  Eigen::MatrixXd qd;   ///< velocities, or no columns when the file has none
  Eigen::MatrixXd qdd;  ///< accelerations, or no columns when the file has none
};

/// Reads @p path: YAML when it ends in .yaml or .yml, CSV otherwise.
/// @throws pemo::InputError naming the file, the line and the item: a missing column or
/// field, a number that is not finite, times not strictly increasing, fewer than 2 points.
GivenTrajectory readTrajectoryFile(const std::string& path);

}  // namespace pemo::app
