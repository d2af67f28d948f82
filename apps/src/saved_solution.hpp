#pragma once

/// @file saved_solution.hpp
/// A solution read back from an output folder of `pemo solve`: the model and the spline that
/// summary.json describes, so `pemo animate` and `pemo export` work from the folder alone.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pemo/multibody/model.hpp"
#include "pemo/spline/joint_trajectory.hpp"

namespace pemo::app {

struct SavedSolution {
  std::string summaryFile;  ///< DIR/summary.json
  nlohmann::json summary;
  multibody::Model
      model;  ///< the URDF with the summary's active and locked joints, gravity, drives
  spline::JointTrajectory trajectory;  ///< exactly the summary's spline and t_f
  Eigen::VectorXd effort;              ///< torque limits of the solve [N m | N], model order
};

/// Reads DIR/summary.json and loads the URDF it names.
/// @throws pemo::InputError naming the file and the key when something is missing or malformed.
SavedSolution loadSavedSolution(const std::string& dir);

}  // namespace pemo::app
