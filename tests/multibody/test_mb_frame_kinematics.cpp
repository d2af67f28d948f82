// Frame kinematics (pose, velocity, acceleration, Jacobian) against Orocos KDL's chain solvers,
// and its q- and qd-derivatives against central finite differences.

#include <gtest/gtest.h>

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>

#include "mb_kdl_reference.hpp"
#include "mb_random_model.hpp"
#include "mb_shared_robots.hpp"
#include "mb_test_util.hpp"
#include "pemo/core/error.hpp"
#include "pemo/multibody/frame_kinematics.hpp"
#include "pemo/multibody/urdf.hpp"

namespace pemo::multibody::test {
namespace {

Eigen::Isometry3d randomPlacement(std::mt19937& rng) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d axis = randomVector(rng, 3, 1.0).normalized();
  t.linear() = Eigen::AngleAxisd(randomVector(rng, 1, 3.0)[0], axis).toRotationMatrix();
  t.translation() = randomVector(rng, 3, 0.3);
  return t;
}

// pemo's frame at (q, qd, qdd) against KDL's on the chain from the root to @p link, then the
// fixed @p tool offset (the frame in the link frame).
void compareWithKdl(const Model& model, const KdlReference& reference, const BodyFrame& frame,
                    const std::string& link, const Eigen::Isometry3d& tool, std::mt19937& rng) {
  const int n = model.nq();
  const Eigen::VectorXd q = randomVector(rng, n, 3.0), qd = randomVector(rng, n, 2.0),
                        qdd = randomVector(rng, n, 5.0);
  Data data(model);
  FrameKinematics kin(model);
  computeFrameKinematics(model, data, frame, q, qd, qdd, kin);
  const KdlReference::FrameMotion expected = reference.frameMotion(q, qd, qdd, link, tool);
  EXPECT_TRUE(nearRelative(kin.pose.matrix(), expected.pose.matrix(), 1e-12)) << link;
  EXPECT_TRUE(nearRelative(kin.jacobian, expected.jacobian, 1e-12)) << link;
  EXPECT_TRUE(nearRelative(kin.velocity, expected.velocity, 1e-11)) << link;
  EXPECT_TRUE(nearRelative(kin.acceleration, expected.acceleration, 1e-10)) << link;
  // The lighter entry point gives the same pose and Jacobian.
  FrameKinematics light(model);
  computeFrameJacobian(model, data, frame, q, light);
  EXPECT_TRUE(nearRelative(light.pose.matrix(), kin.pose.matrix(), 1e-15));
  EXPECT_TRUE(nearRelative(light.jacobian, kin.jacobian, 1e-15));
}

TEST(FrameKinematics, RandomTreesMatchKdl) {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 40; ++trial) {
    RandomTreeOptions options;
    options.joints = 1 + trial % 8;
    options.chain = trial % 3 == 0;
    const Model model = randomModel(rng, options);
    const KdlReference reference(model, -1);
    SCOPED_TRACE("trial " + std::to_string(trial));
    for (int body = 0; body < model.nq(); ++body) {
      const BodyFrame frame{body, randomPlacement(rng)};
      compareWithKdl(model, reference, frame, model.joints[body].childLink, frame.placement, rng);
    }
  }
}

// Every link of a URDF (fixed joints merged into bodies, held joints at their values), with a
// tool offset, against KDL's tree built from urdfdom with the fixed joints kept.
void compareEveryLink(const Model& model, const urdf::ModelInterface& urdf, std::mt19937& rng) {
  ASSERT_EQ(model.links.size(), urdf.links_.size());
  const KdlReference reference(urdf, model, -1);
  for (const Link& link : model.links) {
    SCOPED_TRACE(link.name);
    EXPECT_EQ(model.linkFrame(link.name).body, link.frame.body);
    const Eigen::Isometry3d tool = randomPlacement(rng);
    BodyFrame frame = link.frame;
    frame.placement = frame.placement * tool;
    if (frame.body < 0) {
      // Fixed to the root: a constant pose, no motion.
      Data data(model);
      FrameKinematics kin(model);
      const Eigen::VectorXd z = Eigen::VectorXd::Zero(model.nq());
      computeFrameKinematics(model, data, frame, randomVector(rng, model.nq(), 3.0), z, z, kin);
      EXPECT_TRUE(nearRelative(kin.pose.matrix(), frame.placement.matrix(), 0.0));
      EXPECT_EQ(kin.jacobian.norm(), 0.0);
      continue;
    }
    compareWithKdl(model, reference, frame, link.name, tool, rng);
  }
}

TEST(FrameKinematics, RandomUrdfLinksMatchKdl) {
  std::mt19937 rng(32);
  for (int trial = 0; trial < 15; ++trial) {
    const std::string xml = randomUrdf(rng, 1 + trial % 7);
    const Model model = loadUrdfString(xml, "random.urdf");
    const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
    ASSERT_TRUE(urdf);
    SCOPED_TRACE("trial " + std::to_string(trial) + "\n" + xml);
    compareEveryLink(model, *urdf, rng);
  }
}

TEST(FrameKinematics, SharedRobotLinksMatchKdl) {
  std::mt19937 rng(33);
  for (const SharedRobot& robot : loadSharedRobots()) {
    SCOPED_TRACE(robot.path);
    compareEveryLink(robot.model, *robot.urdf, rng);
  }
}

// Rotation vector of r (small angles), for finite differences of orientation.
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

TEST(FrameKinematics, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(34);
  const double h = 1e-6;
  for (int trial = 0; trial < 30; ++trial) {
    RandomTreeOptions options;
    options.joints = 1 + trial % 7;
    options.chain = trial % 2 == 0;
    const Model model = randomModel(rng, options);
    const int n = model.nq();
    SCOPED_TRACE("trial " + std::to_string(trial));
    const BodyFrame frame{static_cast<int>(rng() % static_cast<unsigned>(n)), randomPlacement(rng)};
    const Eigen::VectorXd q = randomVector(rng, n, 3.0), qd = randomVector(rng, n, 2.0),
                          qdd = randomVector(rng, n, 5.0);
    const Eigen::Vector3d weight = randomVector(rng, 3, 1.0);
    Data data(model);
    FrameKinematics kin(model), plus(model), minus(model);
    computeFrameKinematicsDerivatives(model, data, frame, q, qd, qdd, kin);
    Eigen::MatrixXd hessian(n, n);
    computeFramePositionHessian(model, kin, weight, hessian);
    EXPECT_TRUE(nearRelative(kin.velocity, kin.jacobian * qd, 1e-12));

    Matrix6Xd dv(6, n), da(6, n), dad(6, n), jac(6, n);
    Eigen::MatrixXd dh(n, n);
    for (int k = 0; k < n; ++k) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, k) * h;
      computeFrameKinematics(model, data, frame, q + e, qd, qdd, plus);
      computeFrameKinematics(model, data, frame, q - e, qd, qdd, minus);
      dv.col(k) = (plus.velocity - minus.velocity) / (2 * h);
      da.col(k) = (plus.acceleration - minus.acceleration) / (2 * h);
      jac.col(k) << (plus.pose.translation() - minus.pose.translation()) / (2 * h),
          rotationVector(plus.pose.linear() * minus.pose.linear().transpose()) / (2 * h);
      dh.col(k) =
          (plus.jacobian.topRows<3>() - minus.jacobian.topRows<3>()).transpose() * weight / (2 * h);
      computeFrameKinematics(model, data, frame, q, qd + e, qdd, plus);
      computeFrameKinematics(model, data, frame, q, qd - e, qdd, minus);
      dad.col(k) = (plus.acceleration - minus.acceleration) / (2 * h);
    }
    EXPECT_TRUE(nearRelative(kin.jacobian, jac, 1e-7));
    EXPECT_TRUE(nearRelative(kin.dvelocity_dq, dv, 1e-7));
    EXPECT_TRUE(nearRelative(kin.dacceleration_dq, da, 1e-6));
    EXPECT_TRUE(nearRelative(kin.dacceleration_dqd, dad, 1e-7));
    EXPECT_TRUE(nearRelative(hessian, dh, 1e-7));
    EXPECT_TRUE(nearRelative(hessian, Eigen::MatrixXd(hessian.transpose()), 0.0));
  }
}

TEST(FrameKinematics, BadInputIsAnInputError) {
  std::mt19937 rng(35);
  RandomTreeOptions options;
  options.joints = 3;
  const Model model = randomModel(rng, options);
  Data data(model);
  FrameKinematics kin(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(computeFrameJacobian(model, data, BodyFrame{3, {}}, q, kin), InputError);
  EXPECT_THROW(computeFrameJacobian(model, data, BodyFrame{-2, {}}, q, kin), InputError);
  EXPECT_THROW(computeFrameJacobian(model, data, BodyFrame{0, {}}, Eigen::VectorXd::Zero(2), kin),
               InputError);
  Eigen::MatrixXd wrong(2, 2);
  EXPECT_THROW(computeFramePositionHessian(model, kin, Eigen::Vector3d::Ones(), wrong), InputError);
  EXPECT_THROW(model.linkFrame("no_such_link"), InputError);
  options.joints = 4;
  const Model other = randomModel(rng, options);
  FrameKinematics otherKin(other);
  EXPECT_THROW(computeFrameJacobian(model, data, BodyFrame{0, {}}, q, otherKin), InputError);
}

}  // namespace
}  // namespace pemo::multibody::test
