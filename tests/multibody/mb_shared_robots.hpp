#pragma once
// The real robots of tests/data/robots as the reference suites load them: mimic joints held,
// romeo reduced to its trunk and left arm (its full tree has invalid inertias).

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <string>
#include <vector>

#include "pemo/multibody/model.hpp"

namespace pemo::multibody::test {

struct SharedRobot {
  std::string path;
  urdf::ModelInterfaceSharedPtr urdf;  ///< urdfdom's parse of the same file
  Model model;
};

std::vector<SharedRobot> loadSharedRobots();

}  // namespace pemo::multibody::test
