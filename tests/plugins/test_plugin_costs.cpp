// The paper's three costs: values against hand computations on known samples, gradients against
// central finite differences of L, and their parameter checks.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "pemo/core/error.hpp"
#include "pemo/tasks/cost_plugin.hpp"

namespace {

using pemo::tasks::CostGradient;
using pemo::tasks::CostInstance;
using pemo::tasks::CostLibrary;
using pemo::tasks::CostModelInfo;
using pemo::tasks::CostSample;

std::unique_ptr<CostInstance> makeCost(const std::string& name, const std::string& params,
                                       const CostModelInfo& model) {
  return CostInstance::create(
      CostLibrary::load(std::string(PEMO_TEST_PLUGIN_DIR) + "/pemo_cost_" + name + ".so"), params,
      model);
}

// Three joints like the paper's arm: the first mounted on the torso with its frame rotated
// +90 deg about x (so the root's z axis is the joint frame's y axis), the others moving.
CostModelInfo paperLikeArm() {
  CostModelInfo m;
  m.jointNames = {"shoulder_flexion", "shoulder_abduction", "elbow"};
  m.gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  m.jointRotation = {Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(),
                     Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()};
  m.jointFrameFixed = {true, false, false};
  return m;
}

void fillRandom(CostSample& s, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  s.t = 0.5 + 0.1 * u(rng);
  for (auto* v : {&s.q, &s.qd, &s.qdd, &s.tau})
    for (Eigen::Index i = 0; i < v->size(); ++i) (*v)[i] = u(rng);
  for (Eigen::Index i = 0; i < s.wrench.size(); ++i) s.wrench.data()[i] = 20.0 * u(rng);
}

// Every entry of the analytic gradient against (L(x + h) - L(x - h)) / 2h. The costs are at
// most quadratic, so the difference quotient is exact but for rounding.
void expectGradientMatchesFiniteDifferences(CostInstance& cost, const CostSample& at) {
  CostGradient grad = cost.makeGradient();
  CostGradient scratch = cost.makeGradient();
  cost.running(at, grad);
  const double h = 1e-5;
  CostSample s = at;
  auto check = [&](double& x, double analytic, const std::string& what) {
    const double x0 = x;
    x = x0 + h;
    const double up = cost.running(s, scratch);
    x = x0 - h;
    const double down = cost.running(s, scratch);
    x = x0;
    const double numeric = (up - down) / (2.0 * h);
    EXPECT_NEAR(analytic, numeric, 1e-6 * (1.0 + std::abs(numeric))) << what;
  };
  check(s.t, grad.t, "t");
  for (Eigen::Index i = 0; i < s.q.size(); ++i) {
    check(s.q[i], grad.q[i], "q" + std::to_string(i));
    check(s.qd[i], grad.qd[i], "qd" + std::to_string(i));
    check(s.qdd[i], grad.qdd[i], "qdd" + std::to_string(i));
    check(s.tau[i], grad.tau[i], "tau" + std::to_string(i));
  }
  for (Eigen::Index i = 0; i < s.wrench.size(); ++i)
    check(s.wrench.data()[i], grad.wrench.data()[i], "wrench" + std::to_string(i));
}

// The plugin's second derivatives against central differences of its exact gradient, entry by
// entry (exact but for rounding: the costs are at most quadratic).
void expectHessianMatchesDifferencesOfTheGradient(CostInstance& cost, const CostSample& at) {
  const int nq = static_cast<int>(at.q.size());
  const auto nz = 1 + 4 * nq + static_cast<int>(at.wrench.size());
  Eigen::MatrixXd hess(nz, nz);
  ASSERT_TRUE(cost.secondDerivatives(true, at, hess));
  CostSample s = at;
  std::vector<double*> entries{&s.t};
  for (auto* v : {&s.q, &s.qd, &s.qdd, &s.tau})
    for (Eigen::Index i = 0; i < v->size(); ++i) entries.push_back(&(*v)[i]);
  for (Eigen::Index i = 0; i < s.wrench.size(); ++i) entries.push_back(s.wrench.data() + i);
  CostGradient up = cost.makeGradient(), down = cost.makeGradient();
  const auto flat = [&](const CostGradient& g) {
    Eigen::VectorXd v(nz);
    v << g.t, g.q, g.qd, g.qdd, g.tau,
        Eigen::Map<const Eigen::VectorXd>(g.wrench.data(), g.wrench.size());
    return v;
  };
  const double h = 1e-5;
  for (int m = 0; m < nz; ++m) {
    double& x = *entries[static_cast<std::size_t>(m)];
    const double x0 = x;
    x = x0 + h;
    cost.running(s, up);
    x = x0 - h;
    cost.running(s, down);
    x = x0;
    const Eigen::VectorXd numeric = (flat(up) - flat(down)) / (2.0 * h);
    for (int r = 0; r < nz; ++r)
      EXPECT_NEAR(hess(r, m), numeric[r], 1e-6 * (1.0 + std::abs(numeric[r]))) << r << ", " << m;
  }
}

std::string createError(const std::string& name, const std::string& params,
                        const CostModelInfo& model) {
  try {
    makeCost(name, params, model);
  } catch (const pemo::PluginError& e) {
    return e.what();
  }
  return "";
}

void expectContains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: '" << text << "'";
}

TEST(PluginTimeOptimal, IsOneEverywhereWithZeroGradient) {
  auto cost = makeCost("time_optimal", "", paperLikeArm());
  EXPECT_TRUE(cost->wrenchJoints().empty());
  EXPECT_FALSE(cost->hasTerminal());
  std::mt19937 rng(1);
  CostSample s = cost->makeSample();
  CostGradient g = cost->makeGradient();
  for (int k = 0; k < 5; ++k) {
    fillRandom(s, rng);
    EXPECT_EQ(cost->running(s, g), 1.0);
    EXPECT_EQ(g.t, 0.0);
    EXPECT_EQ(g.q.norm() + g.qd.norm() + g.qdd.norm() + g.tau.norm(), 0.0);
  }
}

TEST(PluginTimeOptimal, RejectsParameters) {
  expectContains(createError("time_optimal", R"({"joint": "elbow"})", paperLikeArm()),
                 "unknown parameter 'joint' (known: none)");
}

TEST(PluginJointLoad, DefaultIsTheFirstJointWithUnitWeights) {
  auto cost = makeCost("joint_load", "{}", paperLikeArm());
  ASSERT_EQ(cost->wrenchJoints(), std::vector<std::string>{"shoulder_flexion"});
  EXPECT_EQ(cost->wrenchJointIndices(), std::vector<int>{0});
  CostSample s = cost->makeSample();
  CostGradient g = cost->makeGradient();
  s.wrench.col(0) << 1, 2, 3, 4, 5, 6;
  s.tau << 7, 100, 100;  // only the chosen joint's force counts
  // 1 + 4 + 9 + 16 + 25 + 36 + 49
  EXPECT_DOUBLE_EQ(cost->running(s, g), 140.0);
  Eigen::Matrix<double, 6, 1> dw;
  dw << 2, 4, 6, 8, 10, 12;
  EXPECT_EQ(g.wrench.col(0), dw);
  EXPECT_EQ(g.tau, Eigen::Vector3d(14, 0, 0));
}

TEST(PluginJointLoad, ChosenJointAndWeights) {
  auto cost = makeCost("joint_load", R"({"joint": "elbow", "weights": [1, 0, 0, 0, 0, 0.5, 2]})",
                       paperLikeArm());
  ASSERT_EQ(cost->wrenchJoints(), std::vector<std::string>{"elbow"});
  EXPECT_EQ(cost->wrenchJointIndices(), std::vector<int>{2});
  CostSample s = cost->makeSample();
  CostGradient g = cost->makeGradient();
  s.wrench.col(0) << 3, 9, 9, 9, 9, -2;
  s.tau << 50, 50, -4;
  // 1*9 + 0.5*4 + 2*16
  EXPECT_DOUBLE_EQ(cost->running(s, g), 43.0);
  EXPECT_DOUBLE_EQ(g.wrench(0, 0), 6.0);
  EXPECT_DOUBLE_EQ(g.wrench(1, 0), 0.0);
  EXPECT_DOUBLE_EQ(g.wrench(5, 0), -2.0);
  EXPECT_EQ(g.tau, Eigen::Vector3d(0, 0, -16));
}

TEST(PluginJointLoad, GradientMatchesFiniteDifferences) {
  std::mt19937 rng(2);
  for (const char* params : {"{}", R"({"joint": "shoulder_abduction",
                                      "weights": [0.3, 1, 2, 0.1, 5, 0, 1.5]})"}) {
    auto cost = makeCost("joint_load", params, paperLikeArm());
    CostSample s = cost->makeSample();
    for (int k = 0; k < 3; ++k) {
      fillRandom(s, rng);
      expectGradientMatchesFiniteDifferences(*cost, s);
    }
  }
}

TEST(PluginJointLoad, ParameterErrors) {
  const auto arm = paperLikeArm();
  expectContains(createError("joint_load", R"({"joint": "wrist"})", arm),
                 "unknown joint 'wrist' (joints: shoulder_flexion, shoulder_abduction, elbow)");
  expectContains(createError("joint_load", R"({"weights": [1, 1, 1]})", arm),
                 "parameter 'weights': expected 7 numbers, got 3");
  expectContains(createError("joint_load", R"({"weights": [1, 1, 1, -1, 1, 1, 1]})", arm),
                 "parameter 'weights': entry 3 must be a finite number >= 0");
  expectContains(createError("joint_load", R"({"weights": [0, 0, 0, 0, 0, 0, 0]})", arm),
                 "all zero");
  expectContains(createError("joint_load", R"({"joint": 2})", arm),
                 "parameter 'joint': expected a string");
  expectContains(createError("joint_load", R"({"wieghts": [1]})", arm),
                 "unknown parameter 'wieghts' (known: joint, weights)");
}

TEST(PluginVerticalTorque, IsMinusTheSquaredMomentAboutTheVertical) {
  auto cost = makeCost("vertical_torque", "", paperLikeArm());
  ASSERT_EQ(cost->wrenchJoints(), std::vector<std::string>{"shoulder_flexion"});
  CostSample s = cost->makeSample();
  CostGradient g = cost->makeGradient();
  // The joint frame is the root rotated +90 deg about x: the vertical (root z) is its y axis,
  // so only m_y = 5 counts.
  s.wrench.col(0) << 1, 2, 3, 4, 5, 6;
  s.tau << 9, 9, 9;
  EXPECT_NEAR(cost->running(s, g), -25.0, 1e-12);
  Eigen::Matrix<double, 6, 1> dw;
  dw << 0, 0, 0, 0, -10, 0;
  EXPECT_LT((g.wrench.col(0) - dw).norm(), 1e-12);
  EXPECT_EQ(g.tau.norm(), 0.0);
}

TEST(PluginVerticalTorque, VerticalFollowsGravity) {
  CostModelInfo arm = paperLikeArm();
  // Gravity along +x of the root: up is -x, which the rotation about x leaves as -x.
  arm.gravity = Eigen::Vector3d(3.0, 0.0, 0.0);
  auto cost = makeCost("vertical_torque", "{}", arm);
  CostSample s = cost->makeSample();
  CostGradient g = cost->makeGradient();
  s.wrench.col(0) << 0, 0, 0, -2, 7, 7;
  EXPECT_NEAR(cost->running(s, g), -4.0, 1e-12);
  EXPECT_NEAR(g.wrench(3, 0), 4.0, 1e-12);  // -2 (m . up) up_x = -2 * 2 * (-1)
}

TEST(PluginVerticalTorque, GradientMatchesFiniteDifferences) {
  CostModelInfo arm = paperLikeArm();
  arm.jointRotation[0] =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
  arm.gravity = Eigen::Vector3d(0.5, -1.0, -9.0);
  auto cost = makeCost("vertical_torque", "", arm);
  std::mt19937 rng(3);
  CostSample s = cost->makeSample();
  for (int k = 0; k < 3; ++k) {
    fillRandom(s, rng);
    expectGradientMatchesFiniteDifferences(*cost, s);
    // And the value against the moment rotated into the root frame.
    CostGradient g = cost->makeGradient();
    const Eigen::Vector3d mRoot = arm.jointRotation[0] * s.wrench.col(0).tail<3>();
    const double vertical = mRoot.dot(-arm.gravity.normalized());
    EXPECT_NEAR(cost->running(s, g), -vertical * vertical, 1e-9 * (1 + vertical * vertical));
  }
}

TEST(PluginVerticalTorque, ParameterErrors) {
  CostModelInfo arm = paperLikeArm();
  expectContains(createError("vertical_torque", R"({"joint": "elbow"})", arm),
                 "joint 'elbow': its frame moves with the joints before it");
  expectContains(createError("vertical_torque", R"({"joint": "elbow"})", arm),
                 "choose a joint mounted on the root (shoulder_flexion)");
  expectContains(createError("vertical_torque", R"({"weights": [1]})", arm),
                 "unknown parameter 'weights' (known: joint)");
  arm.gravity.setZero();
  expectContains(createError("vertical_torque", "", arm), "gravity is zero");
}

}  // namespace

namespace {

TEST(PluginCosts, SecondDerivativesMatchDifferencesOfTheGradient) {
  std::mt19937 rng(9);
  const std::pair<const char*, const char*> costs[] = {
      {"time_optimal", "{}"},
      {"joint_load", R"({"joint": "shoulder_abduction", "weights": [0.3, 1, 2, 0.1, 5, 0, 1.5]})"},
      {"vertical_torque", "{}"}};
  for (const auto& [name, params] : costs) {
    SCOPED_TRACE(name);
    auto cost = makeCost(name, params, paperLikeArm());
    CostSample s = cost->makeSample();
    fillRandom(s, rng);
    expectHessianMatchesDifferencesOfTheGradient(*cost, s);
  }
}

}  // namespace
