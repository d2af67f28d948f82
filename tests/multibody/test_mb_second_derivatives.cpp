// Contracted second derivatives of tau and of joint wrenches against central differences of the
// exact first derivatives (computeInverseDynamicsDerivatives).

#include <gtest/gtest.h>

#include <pemo/core/error.hpp>

#include <string>
#include <vector>

#include "central_differences.hpp"
#include "mb_random_model.hpp"
#include "mb_test_util.hpp"
#include "pemo/multibody/derivatives.hpp"
#include "pemo/multibody/kernel_path.hpp"
#include "pemo/multibody/second_derivatives.hpp"
#include "pemo/multibody/urdf.hpp"

namespace pemo::multibody::test {
namespace {

constexpr double kStep = 1e-6;
constexpr double kRel = 1e-6;

struct Weights {
  Eigen::VectorXd tau;
  std::vector<int> joints;
  Eigen::VectorXd wrench;  // 6 per joint
};

Weights randomWeights(std::mt19937& rng, int n) {
  Weights w;
  w.tau = randomVector(rng, n, 1.0);
  std::bernoulli_distribution pick(0.5);
  for (int k = 0; k < n; ++k) {
    if (pick(rng)) w.joints.push_back(k);
  }
  if (w.joints.empty()) w.joints.push_back(n - 1);
  w.wrench = randomVector(rng, 6 * static_cast<int>(w.joints.size()), 1.0);
  return w;
}

/// lambda . [dtau/dq dtau/dqd dtau/dqdd] + sum_k mu_k . [dW_k/dq ...] from the first-derivative
/// pass, at x = (q, qd, qdd).
Eigen::VectorXd contractedFirstDerivatives(const Model& model, Data& data, const Eigen::VectorXd& x,
                                           const Weights& w) {
  const int n = model.nq();
  computeInverseDynamicsDerivatives(model, data, x.head(n), x.segment(n, n), x.tail(n), w.joints);
  Eigen::VectorXd g(3 * n);
  const Eigen::MatrixXd* dtau[3] = {&data.dtau_dq, &data.dtau_dqd, &data.dtau_dqdd};
  const std::vector<Matrix6Xd>* dw[3] = {&data.dwrench_dq, &data.dwrench_dqd, &data.dwrench_dqdd};
  for (int b = 0; b < 3; ++b) {
    g.segment(b * n, n) = dtau[b]->transpose() * w.tau;
    for (std::size_t k = 0; k < w.joints.size(); ++k) {
      g.segment(b * n, n) += (*dw[b])[k].transpose() * w.wrench.segment<6>(6 * k);
    }
  }
  return g;
}

/// Central differences of the exact contracted first derivatives, column by column.
Eigen::MatrixXd numericHessian(const Model& model, const Eigen::VectorXd& x, const Weights& w) {
  Data data(model);
  return pemo::test::centralDifferences(
      [&](const Eigen::VectorXd& at) { return contractedFirstDerivatives(model, data, at, w); }, x,
      [](double) { return kStep; });
}

struct Result {
  Eigen::VectorXd gradient;
  Eigen::MatrixXd hessian;
};

Result secondDerivatives(const Model& model, const Eigen::VectorXd& x, const Weights& w) {
  const int n = model.nq();
  Data data(model);
  SecondDerivativesData second(model);
  computeInverseDynamicsSecondDerivatives(model, data, second, x.head(n), x.segment(n, n),
                                          x.tail(n), w.tau, w.joints, w.wrench);
  return {second.gradient, second.hessian};
}

/// Everything the Hessian of one model at one random state must satisfy.
::testing::AssertionResult checkHessianAgainst(const Model& model, const Eigen::VectorXd& x,
                                               const Weights& w, const Eigen::MatrixXd& hessian) {
  const Eigen::MatrixXd numeric = numericHessian(model, x, w);
  return nearRelative(hessian, numeric, kRel);
}

void checkModel(const Model& model, std::mt19937& rng) {
  const int n = model.nq();
  Eigen::VectorXd x(3 * n);
  x << randomVector(rng, n, 2.5), randomVector(rng, n, 2.0), randomVector(rng, n, 4.0);
  const Weights w = randomWeights(rng, n);
  const Result r = secondDerivatives(model, x, w);
  Data data(model);
  EXPECT_TRUE(nearRelative(r.gradient, contractedFirstDerivatives(model, data, x, w), 1e-12))
      << "gradient differs from computeInverseDynamicsDerivatives";
  EXPECT_TRUE(checkHessianAgainst(model, x, w, r.hessian));
  EXPECT_TRUE(nearRelative(r.hessian, r.hessian.transpose(), 1e-12)) << "not symmetric";
  EXPECT_EQ(r.hessian.bottomRightCorner(n, n).cwiseAbs().maxCoeff(), 0.0);
}

TEST(MultibodySecondDerivatives, RandomTreesMatchCentralDifferences) {
  std::mt19937 rng(2718);
  for (int trial = 0; trial < 21; ++trial) {
    RandomTreeOptions options;
    options.joints = 1 + trial % 7;
    options.chain = trial % 3 == 0;
    const Model model = randomModel(rng, options);
    int prismatic = 0, rotors = 0;
    for (const Joint& joint : model.joints) {
      prismatic += joint.type == JointType::Prismatic;
      rotors += joint.actuator.rotorInertia > 0.0;
    }
    SCOPED_TRACE("trial " + std::to_string(trial) + ": " + std::to_string(prismatic) +
                 " prismatic, " + std::to_string(rotors) + " rotors");
    checkModel(model, rng);
  }
}

TEST(MultibodySecondDerivatives, RobotsMatchCentralDifferences) {
  const std::string dir = PEMO_ROBOTS_DIR;
  std::mt19937 rng(77);
  std::vector<std::pair<std::string, LoadOptions>> robots;
  for (const char* name : {"ur5_robot", "double_pendulum", "talos_left_arm"}) {
    robots.push_back({dir + "/" + name + ".urdf", {}});
  }
  LoadOptions panda;  // its fingers mimic each other: lock them
  panda.locked = {{"panda_finger_joint1", 0.0}, {"panda_finger_joint2", 0.0}};
  robots.push_back({dir + "/panda.urdf", panda});
  // The full humanoid has right-arm inertias the loader refuses; trunk and left arm are valid.
  LoadOptions romeo;
  romeo.activeJoints = {"TrunkYaw",  "LShoulderPitch", "LShoulderYaw", "LElbowRoll",
                        "LElbowYaw", "LWristRoll",     "LWristYaw",    "LWristPitch"};
  robots.push_back({dir + "/romeo_small.urdf", romeo});
  robots.push_back({std::string(PEMO_SOURCE_DIR) + "/examples/humanoid_arm/humanoid_arm.urdf", {}});
  robots.push_back({std::string(PEMO_SOURCE_DIR) + "/tests/multibody/urdf/geared_arm.urdf", {}});
  for (const auto& [path, options] : robots) {
    SCOPED_TRACE(path);
    const Model model = loadUrdf(path, options);
    for (int trial = 0; trial < 2; ++trial) checkModel(model, rng);
  }
}

// A constraint's sample weights one torque row, or a load cost one wrench: the sweeps then skip
// the terms no weight reaches (markWeightedTerms). Each such contraction must still match central
// differences, and the contractions must add up to the one with every weight.
TEST(MultibodySecondDerivatives, SparseWeightsMatchCentralDifferencesAndAddUp) {
  std::mt19937 rng(515);
  for (int trial = 0; trial < 6; ++trial) {
    RandomTreeOptions options;
    options.joints = 3 + trial;
    options.chain = trial % 2 == 0;
    const Model model = randomModel(rng, options);
    const int n = model.nq();
    SCOPED_TRACE("trial " + std::to_string(trial));
    Eigen::VectorXd x(3 * n);
    x << randomVector(rng, n, 2.5), randomVector(rng, n, 2.0), randomVector(rng, n, 4.0);
    const Weights all = randomWeights(rng, n);
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    Eigen::VectorXd gradientSum = Eigen::VectorXd::Zero(3 * n);
    auto check = [&](const Weights& w, const std::string& what) {
      SCOPED_TRACE(what);
      const Result r = secondDerivatives(model, x, w);
      Data data(model);
      EXPECT_TRUE(nearRelative(r.gradient, contractedFirstDerivatives(model, data, x, w), 1e-12));
      EXPECT_TRUE(checkHessianAgainst(model, x, w, r.hessian));
      sum += r.hessian;
      gradientSum += r.gradient;
    };
    for (int j = 0; j < n; ++j) {
      Weights one{Eigen::VectorXd::Zero(n), {}, Eigen::VectorXd(0)};
      one.tau[j] = all.tau[j];
      check(one, "torque row " + std::to_string(j));
    }
    for (std::size_t k = 0; k < all.joints.size(); ++k) {
      Weights one{Eigen::VectorXd::Zero(n), {all.joints[k]}, all.wrench.segment<6>(6 * k)};
      check(one, "wrench of joint " + std::to_string(all.joints[k]));
    }
    const Result whole = secondDerivatives(model, x, all);
    EXPECT_TRUE(nearRelative(sum, whole.hessian, 1e-12));
    EXPECT_TRUE(nearRelative(gradientSum, whole.gradient, 1e-12));
    const Result none = secondDerivatives(model, x, {Eigen::VectorXd::Zero(n), {}, {}});
    EXPECT_EQ(none.hessian.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(none.gradient.cwiseAbs().maxCoeff(), 0.0);
  }
}

// The comparison must be able to fail: one wrong entry, or the second derivatives of a model
// whose rotors are 1 % off (reflected inertia and gyroscopic terms), must not pass.
TEST(MultibodySecondDerivatives, ABrokenTermFailsTheComparison) {
  const Model model =
      loadUrdf(std::string(PEMO_SOURCE_DIR) + "/examples/humanoid_arm/humanoid_arm.urdf");
  const int n = model.nq();
  std::mt19937 rng(3);
  Eigen::VectorXd x(3 * n);
  x << randomVector(rng, n, 2.5), randomVector(rng, n, 2.0), randomVector(rng, n, 4.0);
  const Weights w = randomWeights(rng, n);
  const Result good = secondDerivatives(model, x, w);
  ASSERT_TRUE(checkHessianAgainst(model, x, w, good.hessian));

  Eigen::MatrixXd wrongEntry = good.hessian;
  wrongEntry(1, n + 2) += 1e-5 * std::max(1.0, good.hessian.cwiseAbs().maxCoeff());
  EXPECT_FALSE(checkHessianAgainst(model, x, w, wrongEntry));

  Model offRotors = model;
  for (Joint& joint : offRotors.joints) joint.actuator.rotorInertia *= 1.01;
  EXPECT_FALSE(checkHessianAgainst(model, x, w, secondDerivatives(offRotors, x, w).hessian));
}

// The sweeps are compiled per kernel path; both give the same numbers to rounding (the suite
// itself also runs once more on the portable path, see CMakeLists.txt).
TEST(MultibodySecondDerivatives, KernelPathsAgree) {
  if (!kernelPathAvailable(KernelPath::Avx2)) {
    GTEST_SKIP() << "this build or CPU has no AVX2 path; the portable path is the only one";
  }
  std::mt19937 rng(44);
  RandomTreeOptions options;
  options.joints = 7;
  const Model model = randomModel(rng, options);
  const int n = model.nq();
  const Eigen::VectorXd q = randomVector(rng, n, 2.5), qd = randomVector(rng, n, 2.0),
                        qdd = randomVector(rng, n, 4.0);
  const Weights w = randomWeights(rng, n);
  Data portable(model), avx2(model);
  portable.kernel = KernelPath::Portable;
  avx2.kernel = KernelPath::Avx2;
  SecondDerivativesData a(model), b(model);
  computeInverseDynamicsSecondDerivatives(model, portable, a, q, qd, qdd, w.tau, w.joints,
                                          w.wrench);
  computeInverseDynamicsSecondDerivatives(model, avx2, b, q, qd, qdd, w.tau, w.joints, w.wrench);
  EXPECT_TRUE(nearRelative(b.hessian, a.hessian, 1e-12));
  EXPECT_TRUE(nearRelative(b.gradient, a.gradient, 1e-12));
}

TEST(MultibodySecondDerivatives, AJointListedTwiceAddsItsWeights) {
  std::mt19937 rng(12);
  RandomTreeOptions options;
  const Model model = randomModel(rng, options);
  const int n = model.nq();
  Eigen::VectorXd x(3 * n);
  x << randomVector(rng, n, 2.0), randomVector(rng, n, 2.0), randomVector(rng, n, 2.0);
  Weights once{randomVector(rng, n, 1.0), {2}, randomVector(rng, 6, 1.0)};
  Weights twice{once.tau, {2, 2}, Eigen::VectorXd(12)};
  const Eigen::VectorXd part = randomVector(rng, 6, 1.0);
  twice.wrench << part, once.wrench - part;
  EXPECT_TRUE(nearRelative(secondDerivatives(model, x, twice).hessian,
                           secondDerivatives(model, x, once).hessian, 1e-13));
}

TEST(MultibodySecondDerivatives, WrongSizesAreInputErrors) {
  std::mt19937 rng(1);
  RandomTreeOptions options;
  options.joints = 3;
  const Model model = randomModel(rng, options);
  options.joints = 4;
  const Model other = randomModel(rng, options);
  Data data(model);
  SecondDerivativesData second(model), otherSecond(other);
  const Eigen::VectorXd z3 = Eigen::VectorXd::Zero(3), z2 = Eigen::VectorXd::Zero(2),
                        w6 = Eigen::VectorXd::Zero(6);
  auto call = [&](SecondDerivativesData& s, const Eigen::VectorXd& qd,
                  const Eigen::VectorXd& lambda, const std::vector<int>& joints,
                  const Eigen::VectorXd& mu) {
    computeInverseDynamicsSecondDerivatives(model, data, s, z3, qd, z3, lambda, joints, mu);
  };
  EXPECT_NO_THROW(call(second, z3, z3, {1}, w6));
  EXPECT_THROW(call(second, z2, z3, {1}, w6), InputError);
  EXPECT_THROW(call(second, z3, z2, {1}, w6), InputError);
  EXPECT_THROW(call(second, z3, z3, {1, 2}, w6), InputError);
  EXPECT_THROW(call(second, z3, z3, {3}, w6), InputError);
  EXPECT_THROW(call(otherSecond, z3, z3, {1}, w6), InputError);
}

}  // namespace
}  // namespace pemo::multibody::test
