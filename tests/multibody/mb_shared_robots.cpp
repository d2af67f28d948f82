#include "mb_shared_robots.hpp"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "pemo/multibody/urdf.hpp"

namespace pemo::multibody::test {

std::vector<SharedRobot> loadSharedRobots() {
  std::vector<SharedRobot> robots;
  for (const char* name :
       {"ur5_robot", "panda", "talos_left_arm", "romeo_small", "double_pendulum"}) {
    SharedRobot robot;
    robot.path = std::string(PEMO_ROBOTS_DIR) + "/" + name + ".urdf";
    std::ifstream in(robot.path);
    std::stringstream text;
    text << in.rdbuf();
    robot.urdf = urdf::parseURDF(text.str());
    if (!robot.urdf) throw std::runtime_error("urdfdom cannot parse " + robot.path);
    LoadOptions options;
    for (const auto& [jn, joint] : robot.urdf->joints_) {
      if (!joint->mimic || joint->type == urdf::Joint::FIXED) continue;
      double hold = 0.0;
      if (joint->limits) hold = std::clamp(0.0, joint->limits->lower, joint->limits->upper);
      options.locked[jn] = hold;
    }
    if (std::string(name) == "romeo_small") {
      // The full humanoid has arm links whose inertias break the triangle inequality (the
      // loader rightly refuses them); the trunk and left arm are valid and form a 8-joint tree.
      options.activeJoints = {"TrunkYaw",  "LShoulderPitch", "LShoulderYaw", "LElbowRoll",
                              "LElbowYaw", "LWristRoll",     "LWristYaw",    "LWristPitch"};
    }
    robot.model = loadUrdf(robot.path, options);
    robots.push_back(std::move(robot));
  }
  return robots;
}

}  // namespace pemo::multibody::test
