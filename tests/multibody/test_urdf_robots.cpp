// Loading the real robots of tests/data/robots: sizes, names, and merged masses checked against
// an independent walk of the same file with urdfdom.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <numeric>
#include <string>
#include <vector>

#include "pemo/core/error.hpp"
#include "pemo/multibody/urdf.hpp"

namespace {

using pemo::multibody::LoadOptions;
using pemo::multibody::loadUrdf;
using pemo::multibody::Model;

std::string robotPath(const std::string& name) {
  return std::string(PEMO_ROBOTS_DIR) + "/" + name + ".urdf";
}

// Mass of every link reachable from `link` without crossing a joint that moves in `model`.
double rigidGroupMass(const urdf::ModelInterface& urdf, const Model& model,
                      const std::string& link) {
  const urdf::LinkConstSharedPtr l = urdf.getLink(link);
  double mass = l->inertial ? l->inertial->mass : 0.0;
  for (const auto& joint : l->child_joints) {
    const bool moves = std::any_of(model.joints.begin(), model.joints.end(),
                                   [&](const auto& j) { return j.name == joint->name; });
    if (!moves) mass += rigidGroupMass(urdf, model, joint->child_link_name);
  }
  return mass;
}

void expectMassesMatchRigidGroups(const std::string& path, const Model& model) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(path);
  ASSERT_TRUE(urdf);
  for (const auto& joint : model.joints) {
    EXPECT_NEAR(joint.body.mass, rigidGroupMass(*urdf, model, joint.childLink),
                1e-12 * joint.body.mass)
        << joint.name;
  }
}

TEST(UrdfRobots, Ur5HasSixJointsInChainOrder) {
  const Model model = loadUrdf(robotPath("ur5_robot"));
  EXPECT_EQ(model.rootLink, "world");
  EXPECT_EQ(model.jointNames(),
            (std::vector<std::string>{"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                      "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"}));
  for (int i = 0; i < model.nq(); ++i) EXPECT_EQ(model.joints[i].parent, i - 1);
  EXPECT_TRUE(model.locked.empty());
  // ee_link and tool0 ride on wrist_3_link through fixed joints.
  EXPECT_EQ(model.joints.back().childLink, "wrist_3_link");
  expectMassesMatchRigidGroups(robotPath("ur5_robot"), model);
}

TEST(UrdfRobots, PandaNeedsItsMimicFingerLocked) {
  try {
    loadUrdf(robotPath("panda"));
    FAIL() << "the mimic joint panda_finger_joint2 was accepted while active";
  } catch (const pemo::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("panda_finger_joint2"), std::string::npos) << e.what();
  }
  LoadOptions options;
  options.locked["panda_finger_joint2"] = 0.0;
  const Model model = loadUrdf(robotPath("panda"), options);
  ASSERT_EQ(model.nq(), 8);
  EXPECT_EQ(model.joints[7].name, "panda_finger_joint1");
  EXPECT_EQ(model.joints[7].type, pemo::multibody::JointType::Prismatic);
  EXPECT_EQ(model.joints[7].parent, 6);  // the hand is merged into panda_joint7's body
  EXPECT_EQ(model.locked.at("panda_finger_joint2"), 0.0);
  expectMassesMatchRigidGroups(robotPath("panda"), model);
}

TEST(UrdfRobots, TalosLeftArmIgnoresTransmissionsOfJointsCutAway) {
  const Model model = loadUrdf(robotPath("talos_left_arm"));
  EXPECT_EQ(model.rootLink, "arm_left_1_link");
  ASSERT_EQ(model.nq(), 7);
  EXPECT_EQ(model.joints.front().name, "arm_left_2_joint");
  EXPECT_EQ(model.joints.back().name, "gripper_left_joint");
  // The gripper's base rides on arm_left_7 through three fixed joints.
  EXPECT_EQ(model.joints.back().parent, model.jointIndex("arm_left_7_joint"));
  expectMassesMatchRigidGroups(robotPath("talos_left_arm"), model);
}

// romeo_small's right shoulder-yaw and elbow-yaw links have principal moments that no mass
// distribution has (0.00066 + 0.00068 < 0.0066): rejected by default, loadable on request.
TEST(UrdfRobots, RomeoWholeNeedsItsBrokenRightArmInertiasAccepted) {
  try {
    loadUrdf(robotPath("romeo_small"));
    FAIL() << "romeo's impossible right-arm inertias were accepted";
  } catch (const pemo::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'RShoulderYaw'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("triangle"), std::string::npos) << e.what();
  }
  LoadOptions options;
  options.requirePhysicalInertia = false;
  const Model model = loadUrdf(robotPath("romeo_small"), options);
  EXPECT_EQ(model.rootLink, "base_link");
  EXPECT_EQ(model.nq(), 31);
  for (int i = 0; i < model.nq(); ++i) EXPECT_LT(model.joints[i].parent, i);
  expectMassesMatchRigidGroups(robotPath("romeo_small"), model);
}

TEST(UrdfRobots, DoublePendulumLoadsUnlessLimitsAreRequired) {
  const Model model = loadUrdf(robotPath("double_pendulum"));
  ASSERT_EQ(model.nq(), 2);
  EXPECT_EQ(model.joints[1].parent, 0);
  expectMassesMatchRigidGroups(robotPath("double_pendulum"), model);
  LoadOptions options;
  options.requireLimits = true;  // its <limit> tags are all zero placeholders
  try {
    loadUrdf(robotPath("double_pendulum"), options);
    FAIL() << "zero effort limits accepted for optimization";
  } catch (const pemo::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("joint1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("double_pendulum.urdf"), std::string::npos) << e.what();
  }
}

// A humanoid reduced to the arm one wants to optimize: the torso chain and everything else is
// held, the arm's first joint hangs off the root through the locked trunk.
TEST(UrdfRobots, RomeoLockedDownToItsLeftArm) {
  LoadOptions options;
  options.activeJoints = {"LShoulderPitch", "LShoulderYaw", "LElbowRoll", "LElbowYaw",
                          "LWristRoll",     "LWristYaw",    "LWristPitch"};
  options.locked["TrunkYaw"] = 0.3;
  const Model model = loadUrdf(robotPath("romeo_small"), options);
  EXPECT_EQ(model.jointNames(), options.activeJoints);
  EXPECT_EQ(model.joints.front().parent, -1);
  EXPECT_EQ(model.locked.size(), 31u - 7u);
  EXPECT_EQ(model.locked.at("TrunkYaw"), 0.3);

  // Shoulder origin = composition of the fixed and locked joints from base_link, by urdfdom.
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(robotPath("romeo_small"));
  ASSERT_TRUE(urdf);
  auto pose = [](const urdf::Pose& p) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                     .toRotationMatrix();
    t.translation() << p.position.x, p.position.y, p.position.z;
    return t;
  };
  const auto trunk = urdf->getJoint("TrunkYaw");
  const Eigen::Vector3d trunkAxis(trunk->axis.x, trunk->axis.y, trunk->axis.z);
  const Eigen::Isometry3d expected =
      pose(urdf->getJoint("waist")->parent_to_joint_origin_transform) *
      pose(trunk->parent_to_joint_origin_transform) *
      Eigen::Isometry3d(Eigen::AngleAxisd(0.3, trunkAxis.normalized())) *
      pose(urdf->getJoint("LShoulderPitch")->parent_to_joint_origin_transform);
  EXPECT_TRUE(model.joints.front().origin.isApprox(expected, 1e-12));
  expectMassesMatchRigidGroups(robotPath("romeo_small"), model);
}

TEST(UrdfRobots, EveryLoadedBodyIsPhysical) {
  LoadOptions panda;
  panda.locked["panda_finger_joint2"] = 0.0;
  LoadOptions romeo;  // its right arm's inertias are impossible; the left arm is fine
  romeo.activeJoints = {"LShoulderPitch", "LShoulderYaw", "LElbowRoll", "LElbowYaw",
                        "LWristRoll",     "LWristYaw",    "LWristPitch"};
  for (const auto& [name, options] :
       std::vector<std::pair<std::string, LoadOptions>>{{"ur5_robot", {}},
                                                        {"panda", panda},
                                                        {"talos_left_arm", {}},
                                                        {"romeo_small", romeo},
                                                        {"double_pendulum", {}}}) {
    const Model model = loadUrdf(robotPath(name), options);
    for (const auto& j : model.joints) {
      EXPECT_GT(j.body.mass, 0.0) << name << " " << j.name;
      EXPECT_TRUE(j.body.inertia.isApprox(j.body.inertia.transpose(), 1e-14));
      EXPECT_GT(j.body.inertia.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff(), 0.0);
      EXPECT_NEAR(j.axis.norm(), 1.0, 1e-15) << name << " " << j.name;
      EXPECT_EQ(model.source, robotPath(name));
    }
  }
}

}  // namespace
