// Physical identities the dynamics must satisfy, independent of how they are computed.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cmath>

#include <pemo/core/error.hpp>

#include "mb_random_model.hpp"
#include "mb_test_util.hpp"
#include "pemo/multibody/dynamics.hpp"
#include "pemo/multibody/kinematics.hpp"

namespace pemo::multibody::test {
namespace {

TEST(MultibodyIdentities, MassMatrixTimesQddPlusNonlinearIsTau) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 30; ++trial) {
    RandomTreeOptions options;
    options.joints = 1 + trial % 8;
    const Model model = randomModel(rng, options);
    const int n = model.nq();
    const Eigen::VectorXd q = randomVector(rng, n, 3), qd = randomVector(rng, n, 2),
                          qdd = randomVector(rng, n, 5);
    Data data(model);
    computeMassMatrix(model, data, q);
    computeNonlinearTerms(model, data, q, qd);
    computeTorques(model, data, q, qd, qdd);
    EXPECT_TRUE(nearRelative(data.massMatrix * qdd + data.nonlinear, data.tau, 1e-12));
  }
}

TEST(MultibodyIdentities, MassMatrixIsSymmetricPositiveDefinite) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 30; ++trial) {
    RandomTreeOptions options;
    options.joints = 1 + trial % 8;
    const Model model = randomModel(rng, options);
    Data data(model);
    computeMassMatrix(model, data, randomVector(rng, model.nq(), 3));
    const Eigen::MatrixXd& m = data.massMatrix;
    EXPECT_TRUE(nearRelative(m, m.transpose().eval(), 1e-14));
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  }
}

// Kinetic energy from M, potential energy from the frame poses (rotors carry no mass).
double energy(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  computeMassMatrix(model, data, q);
  computeForwardKinematics(model, data, q);
  double potential = 0.0;
  for (int j = 0; j < model.nq(); ++j) {
    const Body& b = model.joints[j].body;
    potential -= b.mass * model.gravity.dot(data.framePose[j] * b.com);
  }
  return 0.5 * qd.dot(data.massMatrix * qd) + potential;
}

TEST(MultibodyIdentities, PowerBalanceAlongTrajectory) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    RandomTreeOptions options;
    options.joints = 2 + trial % 6;
    const Model model = randomModel(rng, options);
    const int n = model.nq();
    const Eigen::VectorXd amp = randomVector(rng, n, 1.0), freq = randomVector(rng, n, 3.0),
                          phase = randomVector(rng, n, 3.0);
    auto at = [&](double t, int derivative) {
      Eigen::VectorXd x(n);
      for (int i = 0; i < n; ++i) {
        const double arg = freq[i] * t + phase[i];
        const double w = freq[i];
        x[i] = derivative == 0   ? amp[i] * std::sin(arg)
               : derivative == 1 ? amp[i] * w * std::cos(arg)
                                 : -amp[i] * w * w * std::sin(arg);
      }
      return x;
    };
    Data data(model);
    const double h = 1e-5;
    for (double t : {0.0, 0.37, 1.1}) {
      const double dE = (energy(model, data, at(t + h, 0), at(t + h, 1)) -
                         energy(model, data, at(t - h, 0), at(t - h, 1))) /
                        (2 * h);
      computeTorques(model, data, at(t, 0), at(t, 1), at(t, 2));
      const double power = at(t, 1).dot(data.tau);
      EXPECT_NEAR(dE, power, 1e-6 * std::max(1.0, std::abs(power))) << "t = " << t;
    }
  }
}

// A rotor on a vertical spinning base: the rotor's angular momentum J_r (e.wF + i qd2) e,
// differentiated in the base frame, gives the joint torques and the wrench in closed form.
TEST(MultibodyIdentities, RotorMatchesClosedFormWithGyroscopicCoupling) {
  const double jr = 3e-4, gear = 80.0, beta = 0.4;
  Model model;
  model.source = "rotor";
  Joint base;
  base.name = "base";
  base.axis = Eigen::Vector3d::UnitZ();
  Joint arm = base;
  arm.name = "arm";
  arm.parent = 0;
  arm.axis = Eigen::Vector3d(std::cos(beta), 0, std::sin(beta));
  arm.actuator = {jr, gear};
  model.joints = {base, arm};  // massless bodies: only the rotor has inertia

  const Eigen::Vector2d q(0.7, -1.2), qd(1.5, -2.5), qdd(-3.0, 4.0);
  Data data(model);
  computeInverseDynamics(model, data, q, qd, qdd);

  const Eigen::Vector3d& e = arm.axis;
  const Eigen::Vector3d wF = qd[0] * Eigen::Vector3d::UnitZ();  // base rate, base frame
  const double spin = e.dot(wF) + gear * qd[1];
  const double spinRate = qdd[0] * std::sin(beta) + gear * qdd[1];
  const Eigen::Vector3d moment = jr * (spinRate * e + spin * wF.cross(e));
  Vector6d w2;
  w2 << Eigen::Vector3d::Zero(), moment;
  EXPECT_TRUE(nearRelative(data.wrench[1], w2, 1e-13));
  EXPECT_NEAR(data.tau[1], gear * jr * spinRate, 1e-13);
  EXPECT_NEAR(data.tau[0], jr * spinRate * std::sin(beta), 1e-13);
  Vector6d w1;
  w1 << Eigen::Vector3d::Zero(), Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()) * moment;
  EXPECT_TRUE(nearRelative(data.wrench[0], w1, 1e-13));
  // The reflected inertia i^2 J_r on the diagonal, the coupling gear * J_r sin(beta) off it.
  computeMassMatrix(model, data, q);
  EXPECT_NEAR(data.massMatrix(1, 1), gear * gear * jr, 1e-12);
  EXPECT_NEAR(data.massMatrix(0, 1), gear * jr * std::sin(beta), 1e-12);
}

TEST(MultibodyIdentities, SizesAreCheckedAtEntry) {
  std::mt19937 rng(4);
  const Model model = randomModel(rng, {});
  Data data(model);
  const Eigen::VectorXd ok = Eigen::VectorXd::Zero(model.nq());
  const Eigen::VectorXd bad = Eigen::VectorXd::Zero(model.nq() + 1);
  EXPECT_THROW(computeTorques(model, data, ok, bad, ok), InputError);
  EXPECT_THROW(computeInverseDynamics(model, data, ok, ok, bad), InputError);
  EXPECT_THROW(computeMassMatrix(model, data, bad), InputError);
  EXPECT_THROW(computeForwardKinematics(model, data, bad), InputError);
  const Model other = randomModel(rng, {3});
  EXPECT_THROW(computeTorques(other, data, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3),
                              Eigen::VectorXd::Zero(3)),
               InputError);
}

TEST(MultibodyIdentities, DataRejectsMalformedModels) {
  std::mt19937 rng(6);
  Model model = randomModel(rng, {3});
  model.joints[1].parent = 2;
  try {
    Data data(model);
    FAIL() << "accepted a child before its parent";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'j1'"), std::string::npos) << e.what();
  }
  model = randomModel(rng, {3});
  model.joints[2].axis *= 2.0;
  EXPECT_THROW(Data{model}, InputError);
}

}  // namespace
}  // namespace pemo::multibody::test
