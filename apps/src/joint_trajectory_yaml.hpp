#pragma once

/// @file joint_trajectory_yaml.hpp
/// A ROS trajectory_msgs/JointTrajectory message as YAML (the field names of the message, as
/// `ros2 topic echo` prints it), written by `pemo export` and read by `pemo verify`.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "pemo/tasks/solution_samples.hpp"

namespace pemo::app {

/// Times k / rate for k = 0, 1, ... up to t_f, and t_f itself when the rate does not divide it
/// (a controller must reach the goal) [s]. @throws pemo::InputError unless rate > 0 is finite
/// and gives at most 10^7 points.
Eigen::VectorXd controllerTimes(double finalTime, double rate);

/// One point per column of @p samples: positions, velocities, accelerations, effort (= τ) and
/// time_from_start {sec, nanosec}; `comment` goes in a leading `#` line.
std::string jointTrajectoryYaml(const tasks::SolutionSamples& samples,
                                const std::vector<std::string>& joints, const std::string& comment);

}  // namespace pemo::app
