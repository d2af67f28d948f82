// The link kinematics a cost plugin reads (tasks/src/cost_links.hpp), on ur5 with a tool point
// off a wrist link: the values are the point's pose, velocity and acceleration (against the
// forward kinematics and time differences along a motion), their Jacobian in (q, q̇, q̈) and the
// weighted curvature against central differences.
#include <gtest/gtest.h>

#include <random>

#include "central_differences.hpp"
#include "cost_links.hpp"
#include "pemo/multibody/kinematics.hpp"
#include "task_fixtures.hpp"

namespace {

using pemo::tasks::LinkMatrix;
using pemo::tasks::detail::CostLinks;

constexpr int kRows = PEMO_COST_LINK_SIZE;
const Eigen::Vector3d kOffset(0.03, -0.02, 0.1);

pemo::tasks::Task toolTask() {
  return pemo::test::exampleTask(
      "robots/ur5_tool_acceleration.yaml",
      {"cost.parameters={link: wrist_2_link, offset: [0.03, -0.02, 0.1]}"});
}

struct State {
  Eigen::VectorXd q, qd, qdd;
};

State randomState(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    s.q[i] = 1.5 * u(rng);
    s.qd[i] = 2.0 * u(rng);
    s.qdd[i] = 5.0 * u(rng);
  }
  return s;
}

Eigen::VectorXd flat(const LinkMatrix& m) {
  return Eigen::Map<const Eigen::VectorXd>(m.data(), m.size());
}

Eigen::Matrix3d rotation(const LinkMatrix& m) {
  Eigen::Matrix3d r;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) r(a, b) = m(PEMO_COST_LINK_ROTATION + 3 * a + b, 0);
  return r;
}

Eigen::Vector3d unskew(const Eigen::Matrix3d& s) {
  return {0.5 * (s(2, 1) - s(1, 2)), 0.5 * (s(0, 2) - s(2, 0)), 0.5 * (s(1, 0) - s(0, 1))};
}

// Along q(t) = q + q̇ t + q̈ t²/2, the sample's velocities and accelerations are the time
// derivatives of its pose; the pose is the link frame's (forward kinematics) with the offset.
TEST(CostLinks, ArePoseVelocityAndAccelerationOfTheToolPoint) {
  auto task = toolTask();
  const auto& model = task.model;
  const int n = model.nq();
  CostLinks links(model, *task.cost);
  ASSERT_EQ(links.size(), 1);
  const State s = randomState(n, 3);
  LinkMatrix at = LinkMatrix::Zero(kRows, 1), plus = at, minus = at;
  const double h = 1e-4;
  const auto along = [&](double t, LinkMatrix& out) {
    const Eigen::VectorXd q = s.q + s.qd * t + 0.5 * s.qdd * t * t;
    const Eigen::VectorXd qd = s.qd + s.qdd * t;
    links.evaluate(q, qd, s.qdd, out);
  };
  along(0.0, at);
  along(h, plus);
  along(-h, minus);

  pemo::multibody::Data data(model);
  pemo::multibody::computeForwardKinematics(model, data, s.q);
  const auto& frame = model.linkFrame("wrist_2_link");
  const Eigen::Isometry3d link =
      data.framePose[static_cast<std::size_t>(frame.body)] * frame.placement;
  EXPECT_LE((at.col(0).segment<3>(PEMO_COST_LINK_POSITION) - link * kOffset).norm(), 1e-12);
  EXPECT_LE((rotation(at) - link.linear()).norm(), 1e-12);

  const auto part = [](const LinkMatrix& m, int at) { return m.col(0).segment<3>(at); };
  const double tol = 1e-6;
  EXPECT_LE((part(at, PEMO_COST_LINK_VELOCITY) -
             (part(plus, PEMO_COST_LINK_POSITION) - part(minus, PEMO_COST_LINK_POSITION)) / (2 * h))
                .norm(),
            tol);
  EXPECT_LE((part(at, PEMO_COST_LINK_ACCELERATION) -
             (part(plus, PEMO_COST_LINK_VELOCITY) - part(minus, PEMO_COST_LINK_VELOCITY)) / (2 * h))
                .norm(),
            tol);
  const Eigen::Matrix3d rdot = (rotation(plus) - rotation(minus)) / (2 * h);
  EXPECT_LE(
      (part(at, PEMO_COST_LINK_ANGULAR_VELOCITY) - unskew(rdot * rotation(at).transpose())).norm(),
      tol);
  EXPECT_LE((part(at, PEMO_COST_LINK_ANGULAR_ACCELERATION) -
             (part(plus, PEMO_COST_LINK_ANGULAR_VELOCITY) -
              part(minus, PEMO_COST_LINK_ANGULAR_VELOCITY)) /
                 (2 * h))
                .norm(),
            tol);
  // Not trivially zero: the point moves and turns.
  EXPECT_GT(part(at, PEMO_COST_LINK_ACCELERATION).norm(), 0.1);
  EXPECT_GT(part(at, PEMO_COST_LINK_ANGULAR_VELOCITY).norm(), 0.1);
}

double step(double v) {
  return 1e-6 * std::max(1.0, std::abs(v));
}

TEST(CostLinks, JacobianMatchesCentralDifferences) {
  auto task = toolTask();
  const int n = task.model.nq();
  CostLinks links(task.model, *task.cost);
  const State s = randomState(n, 5);
  LinkMatrix values = LinkMatrix::Zero(kRows, 1);
  Eigen::MatrixXd J(kRows, 3 * n);
  links.differentiate(s.q, s.qd, s.qdd, values, J);
  Eigen::VectorXd y(3 * n);
  y << s.q, s.qd, s.qdd;
  const auto value = [&](const Eigen::VectorXd& at) {
    LinkMatrix out = LinkMatrix::Zero(kRows, 1);
    links.evaluate(at.head(n), at.segment(n, n), at.tail(n), out);
    return flat(out);
  };
  const Eigen::MatrixXd fd = pemo::test::centralDifferences(value, y, step);
  EXPECT_LE((J - fd).cwiseAbs().maxCoeff(), 1e-7 * fd.cwiseAbs().maxCoeff());
  // The values of differentiate() are those of evaluate().
  EXPECT_LE((flat(values) - value(y)).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(CostLinks, CurvatureMatchesDifferencesOfTheWeightedJacobian) {
  auto task = toolTask();
  const int n = task.model.nq();
  CostLinks links(task.model, *task.cost);
  const State s = randomState(n, 11);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd weight(kRows);
  for (int r = 0; r < kRows; ++r) weight[r] = u(rng);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  links.addCurvature(s.q, s.qd, s.qdd, weight, H);
  Eigen::VectorXd y(3 * n);
  y << s.q, s.qd, s.qdd;
  const auto weighted = [&](const Eigen::VectorXd& at) {
    LinkMatrix out = LinkMatrix::Zero(kRows, 1);
    Eigen::MatrixXd J(kRows, 3 * n);
    links.differentiate(at.head(n), at.segment(n, n), at.tail(n), out, J);
    return Eigen::VectorXd(J.transpose() * weight);
  };
  const Eigen::MatrixXd fd = pemo::test::centralDifferences(weighted, y, step);
  EXPECT_LE((H - fd).cwiseAbs().maxCoeff(), 1e-6 * fd.cwiseAbs().maxCoeff());
  EXPECT_LE((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-12 * H.cwiseAbs().maxCoeff());
  // A link the cost does not read adds nothing.
  Eigen::MatrixXd none = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  links.addCurvature(s.q, s.qd, s.qdd, Eigen::VectorXd::Zero(kRows), none);
  EXPECT_TRUE(none.isZero(0.0));
}

}  // namespace
