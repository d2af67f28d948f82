// What the costs are told about the model: joint frames composed at q = 0 and which of them are
// fixed, from a model built in code and from a real URDF.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>

#include "pemo/multibody/urdf.hpp"
#include "pemo/tasks/cost_plugin_model.hpp"

namespace {

Eigen::Matrix3d rot(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

TEST(PluginModelInfo, ComposesFramesAlongEachChain) {
  pemo::multibody::Model model;
  model.gravity = Eigen::Vector3d(0.0, -9.81, 0.0);
  const Eigen::Matrix3d r0 = rot(0.3, Eigen::Vector3d::UnitZ());
  const Eigen::Matrix3d r1 = rot(-1.1, Eigen::Vector3d(1, 1, 0));
  const Eigen::Matrix3d r2 = rot(0.4, Eigen::Vector3d::UnitY());
  const Eigen::Matrix3d r3 = rot(2.0, Eigen::Vector3d::UnitX());
  // A chain 0 -> 1 -> 2 and a second root joint 3.
  const std::pair<int, Eigen::Matrix3d> joints[] = {{-1, r0}, {0, r1}, {1, r2}, {-1, r3}};
  int n = 0;
  for (const auto& [parent, r] : joints) {
    pemo::multibody::Joint j;
    j.name = "j" + std::to_string(n++);
    j.parent = parent;
    j.origin.linear() = r;
    j.origin.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
    model.joints.push_back(j);
  }
  const auto info = pemo::tasks::costModelInfo(model);
  ASSERT_EQ(info.nq(), 4);
  EXPECT_EQ(info.jointNames[2], "j2");
  EXPECT_EQ(info.gravity, model.gravity);
  EXPECT_LT((info.jointRotation[0] - r0).norm(), 1e-14);
  EXPECT_LT((info.jointRotation[1] - r0 * r1).norm(), 1e-14);
  EXPECT_LT((info.jointRotation[2] - r0 * r1 * r2).norm(), 1e-14);
  EXPECT_LT((info.jointRotation[3] - r3).norm(), 1e-14);
  EXPECT_EQ(info.jointFrameFixed, (std::vector<bool>{true, false, false, true}));
}

TEST(PluginModelInfo, PandaFramesFromItsUrdf) {
  const std::string urdf = std::string(PEMO_ROBOTS_DIR) + "/panda.urdf";
  pemo::multibody::LoadOptions options;
  options.locked = {{"panda_finger_joint1", 0.0}, {"panda_finger_joint2", 0.0}};  // mimic pair
  const auto info = pemo::tasks::costModelInfo(pemo::multibody::loadUrdf(urdf, options));
  ASSERT_EQ(info.nq(), 7);
  EXPECT_EQ(info.jointNames[0], "panda_joint1");
  EXPECT_TRUE(info.jointFrameFixed[0]);
  for (int j = 1; j < info.nq(); ++j) EXPECT_FALSE(info.jointFrameFixed[j]) << j;
  // panda.urdf: joint1 <origin rpy="0 0 0">, joint2 <origin rpy="-pi/2 0 0">.
  EXPECT_LT((info.jointRotation[0] - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_LT((info.jointRotation[1] - rot(-M_PI / 2, Eigen::Vector3d::UnitX())).norm(), 1e-12);
}

}  // namespace
