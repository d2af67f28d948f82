// Contracted second derivatives of a frame's kinematics (computeFrameSecondDerivatives) against
// central differences of the exact first derivatives (computeFrameKinematicsDerivatives), block
// by block over (q, qd, qdd), on random trees with prismatic joints and on every link of the
// robots of tests/data/robots.

#include <gtest/gtest.h>

#include <pemo/core/error.hpp>

#include <Eigen/Geometry>

#include <string>

#include "central_differences.hpp"
#include "mb_random_model.hpp"
#include "mb_shared_robots.hpp"
#include "mb_test_util.hpp"
#include "pemo/multibody/frame_second_derivatives.hpp"

namespace pemo::multibody::test {
namespace {

constexpr double kStep = 1e-6;
constexpr double kRel = 1e-6;

FrameWeight randomWeight(std::mt19937& rng) {
  FrameWeight w;
  w.position = randomVector(rng, 3, 1.0);
  w.rotation = Eigen::Map<const Eigen::Matrix3d>(randomVector(rng, 9, 1.0).data());
  w.velocity = randomVector(rng, 6, 1.0);
  w.acceleration = randomVector(rng, 6, 1.0);
  return w;
}

Eigen::Isometry3d randomPlacement(std::mt19937& rng) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(randomVector(rng, 1, 3.0)[0],
                                 Eigen::Vector3d(randomVector(rng, 3, 1.0)).normalized())
                   .toRotationMatrix();
  t.translation() = randomVector(rng, 3, 0.3);
  return t;
}

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d s;
  s << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return s;
}

/// weight . d(position, rotation, velocity, acceleration)/dy at y = (q, qd, qdd), from the
/// first derivatives (dR/dq_k = [w_k]x R).
Eigen::VectorXd weightedFirstDerivatives(const Model& model, const BodyFrame& frame,
                                         const Eigen::VectorXd& y, const FrameWeight& w) {
  const int n = model.nq();
  Data data(model);
  FrameKinematics kin(model);
  computeFrameKinematicsDerivatives(model, data, frame, y.head(n), y.segment(n, n), y.tail(n), kin);
  Eigen::VectorXd g(3 * n);
  for (int k = 0; k < n; ++k) {
    const Eigen::Matrix3d dr = hat(kin.jacobian.col(k).tail<3>()) * kin.pose.linear();
    g[k] = w.position.dot(kin.jacobian.col(k).head<3>()) + w.rotation.cwiseProduct(dr).sum() +
           w.velocity.dot(kin.dvelocity_dq.col(k)) +
           w.acceleration.dot(kin.dacceleration_dq.col(k));
    g[n + k] =
        w.velocity.dot(kin.jacobian.col(k)) + w.acceleration.dot(kin.dacceleration_dqd.col(k));
    g[2 * n + k] = w.acceleration.dot(kin.jacobian.col(k));
  }
  return g;
}

Eigen::MatrixXd exactHessian(const Model& model, const BodyFrame& frame, const Eigen::VectorXd& y,
                             const FrameWeight& w) {
  const int n = model.nq();
  Data data(model);
  FrameKinematics kin(model);
  computeFrameKinematics(model, data, frame, y.head(n), y.segment(n, n), y.tail(n), kin);
  FrameSecondDerivatives second(model);
  computeFrameSecondDerivatives(model, kin, y.segment(n, n), y.tail(n), w, second);
  return second.hessian;
}

/// Every (q, qd, qdd) block of @p hessian against central differences of the weighted first
/// derivatives, each on its own scale.
::testing::AssertionResult checkAgainstDifferences(const Model& model, const BodyFrame& frame,
                                                   const Eigen::VectorXd& y, const FrameWeight& w,
                                                   const Eigen::MatrixXd& hessian) {
  const int n = model.nq();
  const Eigen::MatrixXd numeric = pemo::test::centralDifferences(
      [&](const Eigen::VectorXd& at) { return weightedFirstDerivatives(model, frame, at, w); }, y,
      [](double) { return kStep; });
  const char* names[3] = {"q", "qd", "qdd"};
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      const auto result =
          nearRelative(hessian.block(a * n, b * n, n, n), numeric.block(a * n, b * n, n, n), kRel);
      if (!result) {
        return ::testing::AssertionFailure()
               << "block (" << names[a] << ", " << names[b] << "): " << result.message();
      }
    }
  }
  return ::testing::AssertionSuccess();
}

Eigen::VectorXd randomState(std::mt19937& rng, int n) {
  Eigen::VectorXd y(3 * n);
  y << randomVector(rng, n, 2.5), randomVector(rng, n, 2.0), randomVector(rng, n, 4.0);
  return y;
}

void checkFrame(const Model& model, const BodyFrame& frame, std::mt19937& rng) {
  const int n = model.nq();
  const Eigen::VectorXd y = randomState(rng, n);
  const FrameWeight w = randomWeight(rng);
  const Eigen::MatrixXd H = exactHessian(model, frame, y, w);
  EXPECT_TRUE(checkAgainstDifferences(model, frame, y, w, H));
  EXPECT_TRUE(nearRelative(H, Eigen::MatrixXd(H.transpose()), 0.0)) << "not symmetric";
  EXPECT_EQ(H.bottomRows(n).rightCols(2 * n).cwiseAbs().maxCoeff(), 0.0);
}

TEST(FrameSecondDerivatives, RandomTreesMatchCentralDifferences) {
  std::mt19937 rng(4711);
  int prismaticOnPath = 0;
  for (int trial = 0; trial < 24; ++trial) {
    RandomTreeOptions options;
    options.joints = 1 + trial % 8;
    options.chain = trial % 3 == 0;
    const Model model = randomModel(rng, options);
    const int body = static_cast<int>(rng() % static_cast<unsigned>(model.nq()));
    for (int j = body; j >= 0; j = model.joints[j].parent) {
      prismaticOnPath += model.joints[j].type == JointType::Prismatic;
    }
    SCOPED_TRACE("trial " + std::to_string(trial) + ", body " + std::to_string(body));
    checkFrame(model, BodyFrame{body, randomPlacement(rng)}, rng);
  }
  EXPECT_GT(prismaticOnPath, 3) << "the random trees should exercise prismatic joints";
}

TEST(FrameSecondDerivatives, RobotLinksMatchCentralDifferences) {
  std::mt19937 rng(4712);
  for (const SharedRobot& robot : loadSharedRobots()) {
    for (const Link& link : robot.model.links) {
      SCOPED_TRACE(robot.path + ": " + link.name);
      BodyFrame frame = link.frame;
      frame.placement = frame.placement * randomPlacement(rng);
      checkFrame(robot.model, frame, rng);
    }
  }
}

// The comparison must be able to fail: one wrong entry, or the second derivatives of a tool
// point 1 mm off, must not pass.
TEST(FrameSecondDerivatives, ABrokenTermFailsTheComparison) {
  std::mt19937 rng(4713);
  RandomTreeOptions options;
  options.joints = 6;
  options.chain = true;
  const Model model = randomModel(rng, options);
  const int n = model.nq();
  const BodyFrame frame{n - 1, randomPlacement(rng)};
  const Eigen::VectorXd y = randomState(rng, n);
  const FrameWeight w = randomWeight(rng);
  const Eigen::MatrixXd good = exactHessian(model, frame, y, w);
  ASSERT_TRUE(checkAgainstDifferences(model, frame, y, w, good));

  Eigen::MatrixXd wrongEntry = good;
  wrongEntry(2, n + 4) += 1e-5 * std::max(1.0, good.cwiseAbs().maxCoeff());
  EXPECT_FALSE(checkAgainstDifferences(model, frame, y, w, wrongEntry));

  BodyFrame offPoint = frame;
  offPoint.placement.translation() += Eigen::Vector3d(0.0, 0.0, 1e-3);
  EXPECT_FALSE(checkAgainstDifferences(model, frame, y, w, exactHessian(model, offPoint, y, w)));
}

TEST(FrameSecondDerivatives, AFrameOnTheRootHasNone) {
  std::mt19937 rng(4714);
  const Model model = randomModel(rng, RandomTreeOptions{});
  const Eigen::MatrixXd H = exactHessian(model, BodyFrame{-1, randomPlacement(rng)},
                                         randomState(rng, model.nq()), randomWeight(rng));
  EXPECT_EQ(H.cwiseAbs().maxCoeff(), 0.0);
}

TEST(FrameSecondDerivatives, BadInputIsAnInputError) {
  std::mt19937 rng(4715);
  RandomTreeOptions options;
  options.joints = 3;
  const Model model = randomModel(rng, options);
  options.joints = 4;
  const Model other = randomModel(rng, options);
  FrameKinematics kin(model), otherKin(other);
  FrameSecondDerivatives second(model), otherSecond(other);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(3);
  const FrameWeight w;
  EXPECT_THROW(computeFrameSecondDerivatives(model, kin, Eigen::VectorXd::Zero(2), z, w, second),
               InputError);
  EXPECT_THROW(computeFrameSecondDerivatives(model, kin, z, Eigen::VectorXd::Zero(4), w, second),
               InputError);
  EXPECT_THROW(computeFrameSecondDerivatives(model, otherKin, z, z, w, second), InputError);
  EXPECT_THROW(computeFrameSecondDerivatives(model, kin, z, z, w, otherSecond), InputError);
}

}  // namespace
}  // namespace pemo::multibody::test
