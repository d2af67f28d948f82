// loadUrdfVisuals(): every link lands on the body that carries it, at the pose a model with
// that joint free would give it, and the <visual> elements are read as the file writes them.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "pemo/core/error.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/kinematics.hpp"
#include "pemo/multibody/urdf.hpp"
#include "pemo/multibody/urdf_visuals.hpp"

namespace {

using namespace pemo::multibody;

const std::string kPanda = std::string(PEMO_ROBOTS_DIR) + "/panda.urdf";

// The panda arm with its (mimic) fingers held closed.
Model pandaArm() {
  LoadOptions options;
  options.locked = {{"panda_finger_joint1", 0.0}, {"panda_finger_joint2", 0.0}};
  return loadUrdf(kPanda, options);
}

// World pose of every link of `visuals` at q.
std::map<std::string, Eigen::Isometry3d> linkPoses(const Model& model,
                                                   const std::vector<LinkVisual>& visuals,
                                                   const Eigen::VectorXd& q) {
  Data data(model);
  computeForwardKinematics(model, data, q);
  std::map<std::string, Eigen::Isometry3d> out;
  for (const auto& v : visuals)
    out[v.link] = (v.body < 0 ? Eigen::Isometry3d::Identity()
                              : data.framePose[static_cast<std::size_t>(v.body)]) *
                  v.bodyFromLink;
  return out;
}

TEST(UrdfVisuals, HeldJointsPlaceLinksAsIfTheyMovedThere) {
  LoadOptions all;
  all.locked = {{"panda_finger_joint1", 0.02}, {"panda_finger_joint2", 0.02}};
  const Model free = loadUrdf(kPanda, all);
  LoadOptions held = all;
  held.locked["panda_joint4"] = -1.2;
  held.locked["panda_joint6"] = 1.9;
  const Model arm = loadUrdf(kPanda, held);
  ASSERT_EQ(arm.nq(), free.nq() - 2);

  Eigen::VectorXd qFree(free.nq()), qArm(arm.nq());
  for (int j = 0, k = 0; j < free.nq(); ++j) {
    const std::string& name = free.joints[static_cast<std::size_t>(j)].name;
    const double value = name == "panda_joint4"   ? -1.2
                         : name == "panda_joint6" ? 1.9
                                                  : 0.1 * (j + 1);
    qFree[j] = value;
    if (held.locked.count(name) == 0) qArm[k++] = value;
  }
  const auto visualsFree = loadUrdfVisuals(kPanda, free);
  const auto visualsArm = loadUrdfVisuals(kPanda, arm);
  ASSERT_EQ(visualsFree.size(), visualsArm.size());
  const auto a = linkPoses(free, visualsFree, qFree);
  const auto b = linkPoses(arm, visualsArm, qArm);
  for (const auto& [link, pose] : a) {
    ASSERT_EQ(b.count(link), 1u) << link;
    EXPECT_TRUE(pose.isApprox(b.at(link), 1e-12)) << link;
  }
  // The held fingers sit 0.02 m from the hand, along their axes.
  const Eigen::Vector3d hand = a.at("panda_hand").translation();
  EXPECT_NEAR((a.at("panda_leftfinger").translation() - hand).norm(), std::hypot(0.0584, 0.02),
              1e-12);
}

TEST(UrdfVisuals, ReadsShapesChildrenAndCentresOfMass) {
  const Model model = pandaArm();
  const auto visuals = loadUrdfVisuals(kPanda, model);
  EXPECT_EQ(visuals.front().link, "panda_link0");
  EXPECT_EQ(visuals.front().body, -1);
  int meshes = 0;
  for (const auto& v : visuals)
    for (const auto& s : v.shapes) meshes += s.type == ShapeType::Mesh && !s.mesh.empty();
  EXPECT_GT(meshes, 8);
  for (const auto& v : visuals) {
    if (v.link != "panda_link1") continue;
    ASSERT_EQ(v.childOrigins.size(), 1u);  // panda_joint2 at its URDF origin
    EXPECT_NEAR(v.childOrigins[0].norm(), 0.0, 1e-12);
    EXPECT_GT(v.centerOfMass.norm(), 0.0);
  }
}

TEST(UrdfVisuals, ModelOfAnotherFileIsRefused) {
  const Model model = pandaArm();
  EXPECT_THROW(loadUrdfVisuals(std::string(PEMO_ROBOTS_DIR) + "/ur5_robot.urdf", model),
               pemo::InputError);
}

}  // namespace
