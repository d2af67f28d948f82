// Fixed and locked joints: bodies merged by hand-computed parallel-axis sums, frames composed.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "pemo/multibody/urdf.hpp"
#include "test_urdf_xml.hpp"

namespace {

using namespace pemo::test;
using pemo::multibody::LoadOptions;
using pemo::multibody::loadUrdfString;

// base -j1(revolute z)-> a, and b attached to a at xyz (1,0,0) turned 90 deg about z, either by
// a fixed joint or by a revolute joint about z held at pi/2.
std::string armWithAttachedBody(const std::string& attachment) {
  return urdfRobot(urdfFrame("base") +
                   urdfLink("a", "2", R"(ixx="1" iyy="2" izz="3" ixy="0" ixz="0" iyz="0")") +
                   urdfLink("b", "1", R"(ixx="4" iyy="5" izz="6" ixy="0" ixz="0" iyz="0")",
                            R"(xyz="0 2 0" rpy="0 0 0")") +
                   urdfJoint("j1", "revolute", "base", "a", R"(<axis xyz="0 0 1"/>)") + attachment);
}

// Hand computation: b's COM in a = Rz(90)(0,2,0) + (1,0,0) = (-1,0,0); common COM
// (2*0 + 1*(-1))/3 = (-1/3,0,0). b's inertia in a's axes: Rz(90) diag(4,5,6) Rz^T = diag(5,4,6).
// Parallel axis to the common COM: a at distance 1/3 adds 2/9 on y and z, b at 2/3 adds 4/9.
void expectHandMerged(const pemo::multibody::Body& body) {
  EXPECT_DOUBLE_EQ(body.mass, 3.0);
  EXPECT_TRUE(body.com.isApprox(Eigen::Vector3d(-1.0 / 3.0, 0, 0), 1e-14)) << body.com.transpose();
  const Eigen::Matrix3d expected =
      Eigen::Vector3d(6.0, 6.0 + 6.0 / 9.0, 9.0 + 6.0 / 9.0).asDiagonal();
  EXPECT_TRUE(body.inertia.isApprox(expected, 1e-14)) << body.inertia;
}

TEST(UrdfMerge, FixedJointMergesInertiaByParallelAxisTheorem) {
  const auto model = loadUrdfString(
      armWithAttachedBody(urdfJoint("fix", "fixed", "a", "b",
                                    R"(<origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/>)")),
      "merge.urdf");
  ASSERT_EQ(model.nq(), 1);
  expectHandMerged(model.joints[0].body);
}

TEST(UrdfMerge, LockedJointMergesAtItsHeldAngle) {
  LoadOptions options;
  options.locked["hold"] = M_PI / 2;
  const auto model = loadUrdfString(
      armWithAttachedBody(urdfJoint("hold", "revolute", "a", "b",
                                    R"(<origin xyz="1 0 0"/><axis xyz="0 0 1"/>)"
                                    R"(<limit lower="-2" upper="2" effort="1" velocity="1"/>)")),
      "merge.urdf", options);
  ASSERT_EQ(model.nq(), 1);
  EXPECT_EQ(model.locked.at("hold"), M_PI / 2);
  expectHandMerged(model.joints[0].body);
}

TEST(UrdfMerge, LockedPrismaticJointShiftsTheChild) {
  LoadOptions options;
  options.locked["slide"] = 0.5;
  const auto model =
      loadUrdfString(urdfRobot(urdfFrame("base") + urdfLink("a", "1") + urdfLink("b", "1") +
                               urdfJoint("j1", "revolute", "base", "a", R"(<axis xyz="0 0 1"/>)") +
                               urdfJoint("slide", "prismatic", "a", "b", R"(<axis xyz="0 2 0"/>)")),
                     "slide.urdf", options);
  // Axis normalized to (0,1,0): b's COM at (0,0.5,0); common COM half-way.
  EXPECT_TRUE(model.joints[0].body.com.isApprox(Eigen::Vector3d(0, 0.25, 0), 1e-15));
}

TEST(UrdfMerge, FramesBetweenJointsAreComposedIntoTheOrigin) {
  const auto model =
      loadUrdfString(urdfRobot(urdfFrame("base") + urdfFrame("mount") + urdfLink("l1") +
                               urdfJoint("m", "fixed", "base", "mount",
                                         R"(<origin xyz="0 0 1" rpy="0 0 1.5707963267948966"/>)") +
                               urdfJoint("j1", "revolute", "mount", "l1",
                                         R"(<origin xyz="1 0 0"/><axis xyz="1 1 0"/>)")),
                     "frames.urdf");
  ASSERT_EQ(model.nq(), 1);
  const auto& j = model.joints[0];
  EXPECT_EQ(j.parent, -1);
  EXPECT_EQ(j.parentLink, "mount");
  EXPECT_TRUE(j.origin.translation().isApprox(Eigen::Vector3d(0, 1, 1), 1e-15));
  EXPECT_TRUE(j.origin.linear().isApprox(
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-15));
  EXPECT_TRUE(j.axis.isApprox(Eigen::Vector3d(1, 1, 0).normalized(), 1e-15));
}

TEST(UrdfMerge, LinksFixedToTheRootAreDropped) {
  const auto model = loadUrdfString(
      urdfRobot(urdfLink("base", "50") + urdfLink("pedestal", "20") + urdfLink("l1", "3") +
                urdfJoint("p", "fixed", "base", "pedestal") +
                urdfJoint("j1", "continuous", "pedestal", "l1", R"(<axis xyz="0 0 1"/>)")),
      "root.urdf");
  ASSERT_EQ(model.nq(), 1);
  EXPECT_DOUBLE_EQ(model.joints[0].body.mass, 3.0);
  EXPECT_TRUE(model.joints[0].continuous);
  EXPECT_TRUE(std::isinf(model.joints[0].limits.lower));
  EXPECT_TRUE(std::isinf(model.joints[0].limits.effort));  // no <limit> at all
}

TEST(UrdfMerge, DepthFirstOrderWithSiblingsInUrdfdomsOrder) {
  // Tree: base -> a -> {b -> c, d}, the sibling jd written before jb.
  const std::string xml =
      urdfRobot(urdfFrame("base") + urdfLink("a") + urdfLink("b") + urdfLink("c") + urdfLink("d") +
                urdfJoint("ja", "revolute", "base", "a") + urdfJoint("jd", "revolute", "a", "d") +
                urdfJoint("jb", "revolute", "a", "b") + urdfJoint("jc", "revolute", "b", "c"));
  const auto model = loadUrdfString(xml, "tree.urdf");
  const auto urdf = urdf::parseURDF(xml);
  ASSERT_TRUE(urdf);
  std::vector<std::string> expected;
  std::function<void(const urdf::Link&)> walk = [&](const urdf::Link& link) {
    for (const auto& joint : link.child_joints) {
      expected.push_back(joint->name);
      walk(*urdf->getLink(joint->child_link_name));
    }
  };
  walk(*urdf->getRoot());
  EXPECT_EQ(model.jointNames(), expected);
  EXPECT_EQ(model.joints[model.jointIndex("jd")].parent, model.jointIndex("ja"));
  EXPECT_EQ(model.joints[model.jointIndex("jc")].parent, model.jointIndex("jb"));
}

TEST(UrdfMerge, UnlistedJointsAreHeldAtZeroOrTheNearerLimit) {
  LoadOptions options;
  options.activeJoints = {"j1"};
  const auto model = loadUrdfString(
      urdfRobot(urdfFrame("base") + urdfLink("l1") + urdfLink("l2") + urdfLink("l3") +
                urdfLink("l4") + urdfJoint("j1", "revolute", "base", "l1") +
                urdfJoint("above", "revolute", "l1", "l2",
                          R"(<limit lower="0.5" upper="1" effort="1" velocity="1"/>)") +
                urdfJoint("below", "prismatic", "l2", "l3",
                          R"(<limit lower="-1" upper="-0.2" effort="1" velocity="1"/>)") +
                urdfJoint("free", "continuous", "l3", "l4")),
      "hold.urdf", options);
  ASSERT_EQ(model.nq(), 1);
  EXPECT_EQ(model.locked.at("above"), 0.5);
  EXPECT_EQ(model.locked.at("below"), -0.2);
  EXPECT_EQ(model.locked.at("free"), 0.0);
  EXPECT_DOUBLE_EQ(model.joints[0].body.mass, 4.0);
}

TEST(UrdfMerge, GravityOptionReplacesTheDefault) {
  EXPECT_TRUE(
      loadUrdfString(twoLinkArm(), "g.urdf").gravity.isApprox(Eigen::Vector3d(0, 0, -9.81)));
  LoadOptions options;
  options.gravity = Eigen::Vector3d(9.81, 0, 0);
  EXPECT_EQ(loadUrdfString(twoLinkArm(), "g.urdf", options).gravity, Eigen::Vector3d(9.81, 0, 0));
}

TEST(UrdfMerge, LimitsAreCopied) {
  const auto model = loadUrdfString(
      urdfRobot(urdfFrame("base") + urdfLink("l1") +
                urdfJoint("j1", "revolute", "base", "l1",
                          R"(<limit lower="-0.5" upper="2" effort="40" velocity="3"/>)")),
      "lim.urdf");
  const auto& l = model.joints[0].limits;
  EXPECT_EQ(l.lower, -0.5);
  EXPECT_EQ(l.upper, 2.0);
  EXPECT_EQ(l.effort, 40.0);
  EXPECT_EQ(l.velocity, 3.0);
}

}  // namespace
