// Torques and reaction wrenches against Orocos KDL, an independent Newton-Euler implementation.

#include <gtest/gtest.h>

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "mb_kdl_reference.hpp"
#include "mb_random_model.hpp"
#include "mb_shared_robots.hpp"
#include "mb_test_util.hpp"
#include "pemo/multibody/derivatives.hpp"
#include "pemo/multibody/dynamics.hpp"
#include "pemo/multibody/kinematics.hpp"
#include "pemo/multibody/urdf.hpp"

namespace pemo::multibody::test {
namespace {

constexpr double kRel = 1e-9;

struct State {
  Eigen::VectorXd q, qd, qdd;
};

State randomState(std::mt19937& rng, int n) {
  return {randomVector(rng, n, 3.0), randomVector(rng, n, 2.0), randomVector(rng, n, 5.0)};
}

// Every joint's wrench and all torques, from all three evaluation paths, against KDL.
void compareWithKdl(const Model& model, const State& s,
                    const std::function<KdlReference(int)>& reference) {
  Data data(model);
  computeInverseDynamics(model, data, s.q, s.qd, s.qdd);
  Data fast(model);
  computeTorques(model, fast, s.q, s.qd, s.qdd);
  Data deriv(model);
  computeInverseDynamicsDerivatives(model, deriv, s.q, s.qd, s.qdd, {});
  const KdlReference::Result plain = reference(-1).inverseDynamics(s.q, s.qd, s.qdd);
  EXPECT_TRUE(nearRelative(data.tau, plain.tau, kRel));
  EXPECT_TRUE(nearRelative(fast.tau, plain.tau, kRel));
  EXPECT_TRUE(nearRelative(deriv.tau, plain.tau, kRel));
  for (int k = 0; k < model.nq(); ++k) {
    const KdlReference::Result r = reference(k).inverseDynamics(s.q, s.qd, s.qdd);
    EXPECT_TRUE(nearRelative(r.tau, plain.tau, kRel)) << "virtual joints changed the torques";
    EXPECT_TRUE(nearRelative(data.wrench[k], r.wrench, kRel)) << "joint " << model.joints[k].name;
    EXPECT_TRUE(nearRelative(deriv.wrench[k], r.wrench, kRel)) << "joint " << model.joints[k].name;
    EXPECT_TRUE(nearRelative(data.Qc[k].head<6>(), r.wrench, kRel));
    EXPECT_DOUBLE_EQ(data.Qc[k][6], data.tau[k]);
  }
}

TEST(MultibodyKdl, RandomTreesMatchKdl) {
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 40; ++trial) {
    RandomTreeOptions options;
    options.joints = 1 + trial % 8;
    options.chain = trial % 3 == 0;
    const Model model = randomModel(rng, options);
    const State s = randomState(rng, model.nq());
    SCOPED_TRACE("trial " + std::to_string(trial));
    compareWithKdl(model, s, [&](int k) { return KdlReference(model, k); });
  }
}

TEST(MultibodyKdl, RandomUrdfTreesWithFixedJointsMatchKdl) {
  std::mt19937 rng(777);
  for (int trial = 0; trial < 20; ++trial) {
    const std::string xml = randomUrdf(rng, 1 + trial % 7);
    const Model model = loadUrdfString(xml, "random.urdf");
    const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
    ASSERT_TRUE(urdf);
    const State s = randomState(rng, model.nq());
    SCOPED_TRACE("trial " + std::to_string(trial) + "\n" + xml);
    compareWithKdl(model, s, [&](int k) { return KdlReference(*urdf, model, k); });
  }
}

TEST(MultibodyKdl, ForwardKinematicsMatchesKdl) {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 10; ++trial) {
    const std::string xml = randomUrdf(rng, 2 + trial % 6);
    const Model model = loadUrdfString(xml, "random.urdf");
    const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
    ASSERT_TRUE(urdf);
    const KdlReference reference(*urdf, model, -1);
    const Eigen::VectorXd q = randomVector(rng, model.nq(), 3.0);
    Data data(model);
    computeForwardKinematics(model, data, q);
    for (int j = 0; j < model.nq(); ++j) {
      const Eigen::Isometry3d expected = reference.linkPose(q, model.joints[j].childLink);
      EXPECT_TRUE(nearRelative(data.framePose[j].matrix(), expected.matrix(), 1e-12))
          << model.joints[j].childLink;
    }
  }
}

TEST(MultibodyKdl, SharedRobotsMatchKdl) {
  std::mt19937 rng(4242);
  for (const SharedRobot& robot : loadSharedRobots()) {
    SCOPED_TRACE(robot.path);
    const Model& model = robot.model;
    ASSERT_GT(model.nq(), 0);
    for (int trial = 0; trial < 3; ++trial) {
      const State s = randomState(rng, model.nq());
      compareWithKdl(model, s, [&](int k) { return KdlReference(*robot.urdf, model, k); });
    }
  }
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(MultibodyKdl, PointMassLinksLoadAndMatchKdl) {
  // Links with zero (or semi-definite) rotational inertia are physical; the arm loads and its
  // torques, wrenches and mass matrix agree with KDL's, which takes such links as given.
  const std::string path =
      std::string(PEMO_SOURCE_DIR) + "/tests/multibody/urdf/point_mass_arm.urdf";
  const std::string xml = readFile(path);
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
  ASSERT_TRUE(urdf);
  const Model model = loadUrdf(path);
  ASSERT_EQ(model.nq(), 3);
  EXPECT_LT(model.joints[2].body.inertia.norm(), 1e-15) << "the forearm is a point mass";
  std::mt19937 rng(99);
  for (int trial = 0; trial < 5; ++trial) {
    const State s = randomState(rng, model.nq());
    compareWithKdl(model, s, [&](int k) { return KdlReference(*urdf, model, k); });
    // M(q) from the torques' columns (qd = 0, no gravity term difference) is M of the algorithm.
    Data data(model);
    computeMassMatrix(model, data, s.q);
    Data columns(model);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nq());
    computeInverseDynamics(model, columns, s.q, zero, zero);
    const Eigen::VectorXd gravityTau = columns.tau;
    for (int j = 0; j < model.nq(); ++j) {
      computeInverseDynamics(model, columns, s.q, zero, Eigen::VectorXd::Unit(model.nq(), j));
      EXPECT_TRUE(nearRelative(Eigen::VectorXd(columns.tau - gravityTau),
                               Eigen::VectorXd(data.massMatrix.col(j)), kRel));
    }
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(data.massMatrix).eigenvalues()[0],
              1e-6);
  }
}

}  // namespace
}  // namespace pemo::multibody::test
