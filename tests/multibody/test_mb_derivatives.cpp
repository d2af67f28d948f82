// Analytic derivatives of tau and of the joint wrenches against central finite differences.

#include <gtest/gtest.h>

#include <filesystem>

#include "mb_random_model.hpp"
#include "mb_test_util.hpp"
#include "pemo/multibody/derivatives.hpp"
#include "pemo/multibody/dynamics.hpp"
#include "pemo/multibody/urdf.hpp"

namespace pemo::multibody::test {
namespace {

constexpr double kStep = 1e-6;
constexpr double kRel = 1e-6;

struct Numeric {
  Eigen::MatrixXd dtau[3];
  std::vector<Matrix6Xd> dwrench[3];
};

// Central differences of computeInverseDynamics in q, qd and qdd.
Numeric finiteDifferences(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const Eigen::VectorXd& qdd) {
  const int n = model.nq();
  Numeric num;
  Data plus(model), minus(model);
  for (int which = 0; which < 3; ++which) {
    num.dtau[which].resize(n, n);
    num.dwrench[which].assign(n, Matrix6Xd(6, n));
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd x[3] = {q, qd, qdd}, y[3] = {q, qd, qdd};
      x[which][i] += kStep;
      y[which][i] -= kStep;
      computeInverseDynamics(model, plus, x[0], x[1], x[2]);
      computeInverseDynamics(model, minus, y[0], y[1], y[2]);
      num.dtau[which].col(i) = (plus.tau - minus.tau) / (2 * kStep);
      for (int k = 0; k < n; ++k) {
        num.dwrench[which][k].col(i) = (plus.wrench[k] - minus.wrench[k]) / (2 * kStep);
      }
    }
  }
  return num;
}

void checkDerivatives(const Model& model, std::mt19937& rng) {
  const int n = model.nq();
  const Eigen::VectorXd q = randomVector(rng, n, 2.5), qd = randomVector(rng, n, 2.0),
                        qdd = randomVector(rng, n, 4.0);
  std::vector<int> all(n);
  for (int k = 0; k < n; ++k) all[k] = k;
  Data data(model);
  computeInverseDynamicsDerivatives(model, data, q, qd, qdd, all);
  const Numeric num = finiteDifferences(model, q, qd, qdd);
  const Eigen::MatrixXd* analytic[3] = {&data.dtau_dq, &data.dtau_dqd, &data.dtau_dqdd};
  const std::vector<Matrix6Xd>* wrench[3] = {&data.dwrench_dq, &data.dwrench_dqd,
                                             &data.dwrench_dqdd};
  const char* names[3] = {"q", "qd", "qdd"};
  for (int which = 0; which < 3; ++which) {
    EXPECT_TRUE(nearRelative(*analytic[which], num.dtau[which], kRel)) << "dtau/d" << names[which];
    for (int k = 0; k < n; ++k) {
      EXPECT_TRUE(nearRelative((*wrench[which])[k], num.dwrench[which][k], kRel))
          << "dW/d" << names[which] << " of joint " << model.joints[k].name;
    }
  }
  computeMassMatrix(model, data, q);
  EXPECT_TRUE(nearRelative(data.dtau_dqdd, data.massMatrix, 1e-12));
}

TEST(MultibodyDerivatives, RandomTreesMatchCentralDifferences) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 24; ++trial) {
    RandomTreeOptions options;
    options.joints = 1 + trial % 7;
    options.chain = trial % 4 == 0;
    const Model model = randomModel(rng, options);
    SCOPED_TRACE("trial " + std::to_string(trial));
    checkDerivatives(model, rng);
  }
}

TEST(MultibodyDerivatives, RequestedSubsetInGivenOrder) {
  std::mt19937 rng(5);
  RandomTreeOptions options;
  options.joints = 6;
  const Model model = randomModel(rng, options);
  const Eigen::VectorXd q = randomVector(rng, 6, 2), qd = randomVector(rng, 6, 2),
                        qdd = randomVector(rng, 6, 2);
  Data all(model), some(model);
  computeInverseDynamicsDerivatives(model, all, q, qd, qdd, {0, 1, 2, 3, 4, 5});
  some.requestWrenchDerivatives({4, 1});
  computeInverseDynamicsDerivatives(model, some, q, qd, qdd, {4, 1});
  ASSERT_EQ(some.dwrench_dq.size(), 2u);
  EXPECT_TRUE(nearRelative(some.dwrench_dq[0], all.dwrench_dq[4], 1e-14));
  EXPECT_TRUE(nearRelative(some.dwrench_dqd[1], all.dwrench_dqd[1], 1e-14));
  EXPECT_TRUE(nearRelative(some.dtau_dq, all.dtau_dq, 1e-14));
}

// The paper arm has a geared rotor on every joint, each on a moving parent (reflected inertia,
// coupling and gyroscopic terms all enter the derivatives).
TEST(MultibodyDerivatives, PaperArmWithRotorsMatchesCentralDifferences) {
  const Model model =
      loadUrdf(std::string(PEMO_SOURCE_DIR) + "/examples/humanoid_arm/humanoid_arm.urdf");
  int rotors = 0;
  for (const Joint& joint : model.joints) rotors += joint.actuator.rotorInertia > 0.0;
  ASSERT_EQ(rotors, model.nq());
  std::mt19937 rng(17);
  checkDerivatives(model, rng);
}

TEST(MultibodyDerivatives, SharedRobotsMatchCentralDifferences) {
  const std::string dir = PEMO_ROBOTS_DIR;
  std::mt19937 rng(31);
  for (const char* name : {"ur5_robot", "double_pendulum", "panda"}) {
    SCOPED_TRACE(name);
    LoadOptions options;
    if (std::string(name) == "panda") options.locked = {{"panda_finger_joint2", 0.0}};
    const Model model = loadUrdf(dir + "/" + name + ".urdf", options);
    checkDerivatives(model, rng);
  }
}

}  // namespace
}  // namespace pemo::multibody::test
