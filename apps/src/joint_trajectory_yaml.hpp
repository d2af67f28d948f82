#pragma once

/// @file joint_trajectory_yaml.hpp
/// A ROS trajectory_msgs/JointTrajectory message as YAML (the field names of the message, as
/// `ros2 topic echo` prints it), written by `pemo export` and read by `pemo verify`.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "pemo/spline/joint_trajectory.hpp"
#include "pemo/tasks/solution_samples.hpp"

namespace pemo::app {

/// Times k / rate for k = 0, 1, ... up to half a period before t_f, then t_f (a controller must
/// reach the goal), each rounded to whole nanoseconds (t_f down) [s]. @throws pemo::InputError
/// unless rate > 0 is finite and gives at most 10^7 points.
Eigen::VectorXd controllerTimes(double finalTime, double rate);

/// @p times (ascending, from controllerTimes) with the spline's interior knots added, rounded
/// down to nanoseconds [s]. Between knots the spline is one polynomial of degree ≤ 5 per joint,
/// so a quintic through positions, velocities and accelerations at these times (what a
/// JointTrajectory controller and `pemo verify` interpolate) is the spline itself; without the
/// knots it differs by O(1/rate²) wherever a knot falls between two points.
Eigen::VectorXd withKnots(const Eigen::VectorXd& times, const spline::JointTrajectory& trajectory);

/// One point per column of @p samples: positions, velocities, accelerations, effort (= τ) and
/// time_from_start {sec, nanosec}; `comment` goes in a leading `#` line.
std::string jointTrajectoryYaml(const tasks::SolutionSamples& samples,
                                const std::vector<std::string>& joints, const std::string& comment);

}  // namespace pemo::app
