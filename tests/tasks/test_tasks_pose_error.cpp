// The pose residual (tasks/src/pose_error.hpp) the goal-pose and via-point rows and the inverse
// kinematics share: its rows tell an angle of pi from 0, its exact first and second derivatives
// match central differences at any angle, and the inverse kinematics does not stop at pi.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <vector>

#include "inverse_kinematics.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/frame_kinematics.hpp"
#include "pose_error.hpp"
#include "task_fixtures.hpp"

namespace {

namespace detail = pemo::tasks::detail;
using pemo::tasks::PoseTarget;

PoseTarget rotatedTarget() {
  PoseTarget target;
  target.link = "tool0";
  target.position = Eigen::Vector3d(0.5, 0.4, 0.3);
  target.hasOrientation = true;
  target.rotation =
      Eigen::Quaterniond(0.013678, 0.793430, -0.574202, -0.201430).normalized().toRotationMatrix();
  target.positionTolerance = 0.001;
  target.orientationTolerance = 0.01;
  return target;
}

bool within(const PoseTarget& target, const Eigen::VectorXd& r, int row) {
  const detail::RowBounds b = detail::poseResidualBounds(target, row);
  return r[row] >= b.lower && r[row] <= b.upper;
}

// The rotation rows sin(angle) axis vanish at pi as at 0: the cosine row alone rejects pi.
TEST(TasksPoseError, AnAngleNearPiViolatesTheRowsTheRotationRowsAloneWouldPass) {
  const PoseTarget target = rotatedTarget();
  ASSERT_EQ(detail::poseResidualSize(target), 7);
  const std::vector<Eigen::Vector3d> axes{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                          Eigen::Vector3d::UnitZ(),
                                          Eigen::Vector3d(1.0, -2.0, 0.5).normalized()};
  for (const Eigen::Vector3d& axis : axes) {
    for (const double angle : {0.005, M_PI - 0.005, M_PI}) {
      SCOPED_TRACE("angle " + std::to_string(angle));
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = target.rotation * Eigen::AngleAxisd(angle, axis).toRotationMatrix();
      pose.translation() = target.position;
      Eigen::VectorXd r(7);
      detail::poseResidual(target, pose, r);
      for (int row = 0; row < 6; ++row) EXPECT_TRUE(within(target, r, row)) << "row " << row;
      EXPECT_NEAR(r[6], std::cos(angle), 1e-12);
      EXPECT_EQ(within(target, r, 6), angle < M_PI / 2);
    }
  }
}

// dr/dq and Σ w_i d²r_i/dq² against central differences at joint values all over the circle,
// where the rotation error takes every angle (the rows of a solve see small ones only).
TEST(TasksPoseError, DerivativesMatchCentralDifferencesAtAnyAngle) {
  auto task =
      pemo::test::taskFromFile(std::string(PEMO_SOURCE_DIR) + "/tests/tasks/ur5_via_problem.yaml");
  const auto& model = task.model;
  const PoseTarget& target = task.spec.viaPoints.at(0).pose;
  ASSERT_TRUE(target.hasOrientation);
  const auto frame = detail::targetFrame(model, target);
  const int n = model.nq(), m = detail::poseResidualSize(target);
  pemo::multibody::Data data(model);
  pemo::multibody::FrameKinematics kin(model);
  const auto residual = [&](const Eigen::VectorXd& q) {
    pemo::multibody::computeFrameJacobian(model, data, frame, q, kin);
    Eigen::VectorXd r(m);
    detail::poseResidual(target, kin.pose, r);
    return r;
  };
  const auto jacobian = [&](const Eigen::VectorXd& q) {
    pemo::multibody::computeFrameJacobian(model, data, frame, q, kin);
    Eigen::MatrixXd G(m, n);
    detail::poseResidualJacobian(target, kin, G);
    return G;
  };
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), weight(-1.0, 1.0);
  bool sawObtuse = false;
  for (int trial = 0; trial < 8; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Eigen::VectorXd q(n), w(m);
    for (int i = 0; i < n; ++i) q[i] = angle(rng);
    for (int i = 0; i < m; ++i) w[i] = weight(rng);
    sawObtuse = sawObtuse || residual(q)[6] < 0.0;
    const Eigen::MatrixXd G = jacobian(q);
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n), scratch(n, n);
    detail::addPoseResidualHessian(model, target, kin, w, H, scratch);
    constexpr double h = 1e-6;
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      const Eigen::VectorXd dr = (residual(qp) - residual(qm)) / (2 * h);
      const Eigen::VectorXd dg = (jacobian(qp) - jacobian(qm)).transpose() * w / (2 * h);
      for (int row = 0; row < m; ++row)
        EXPECT_NEAR(G(row, k), dr[row], 1e-7) << "dr_" << row << "/dq_" << k;
      for (int l = 0; l < n; ++l)
        EXPECT_NEAR(H(l, k), dg[l], 1e-6) << "H(" << l << ", " << k << ")";
    }
  }
  EXPECT_TRUE(sawObtuse) << "no trial had an angle above pi/2";
}

// From a guess whose pose is the target's turned by pi about the tool axis (the residual's
// rotation and position rows are zero there), the inverse kinematics must go on to a pose that
// reaches the target.
TEST(TasksPoseError, InverseKinematicsDoesNotStopAtAnAngleOfPi) {
  auto task =
      pemo::test::taskFromFile(std::string(PEMO_SOURCE_DIR) + "/tests/tasks/ur5_via_problem.yaml");
  const auto& model = task.model;
  PoseTarget target = task.spec.viaPoints.at(0).pose;
  Eigen::VectorXd q(6);
  q << 0.6, -0.9, 0.7, -1.2, -1.2, 0.25;
  pemo::multibody::Data data(model);
  pemo::multibody::FrameKinematics kin(model);
  const auto frame = detail::targetFrame(model, target);
  pemo::multibody::computeFrameJacobian(model, data, frame, q, kin);
  target.position = kin.pose.translation();
  target.rotation = kin.pose.linear();
  Eigen::VectorXd guess = q;
  guess[5] += M_PI;
  pemo::multibody::computeFrameJacobian(model, data, frame, guess, kin);
  Eigen::VectorXd r(7);
  detail::poseResidual(target, kin.pose, r);
  ASSERT_LT(r.head<6>().norm(), 1e-12) << "the guess is not at the pi branch";
  ASSERT_NEAR(r[6], -1.0, 1e-12);
  const detail::IkResult ik = detail::solveInverseKinematics(
      model, target, guess, task.spec.limits.lower, task.spec.limits.upper);
  EXPECT_TRUE(ik.reached);
  EXPECT_LE(ik.orientationError, target.orientationTolerance);
  EXPECT_LE(ik.positionError, target.positionTolerance);
}

}  // namespace
