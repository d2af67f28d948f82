#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <Eigen/Geometry>
#include <cstdio>

#include "pemo/core/error.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/frame_kinematics.hpp"
#include "pemo/tasks/problem_file.hpp"
#include "pemo/tasks/task_links.hpp"
#include "task_fixtures.hpp"

namespace {

using pemo::tasks::parseProblemText;

// A valid problem next to the example URDF; each test breaks one thing.
const std::string kPath = pemo::test::examplePath("humanoid_arm/test_problem.yaml");
const std::string kValid = R"(model:
  urdf: humanoid_arm.urdf
trajectory:
  samples: 50
  final_time: 2.0
start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}
goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4}
cost:
  plugin: joint_load
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The error must be an InputError whose message names the file and every `mentions` piece.
void expectInputError(const std::string& text, const std::vector<std::string>& mentions,
                      const std::vector<std::string>& overrides = {}) {
  try {
    parseProblemText(text, kPath, overrides);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const pemo::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("test_problem.yaml"), std::string::npos) << message;
    for (const auto& m : mentions) EXPECT_NE(message.find(m), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
  }
}

TEST(TasksProblemFile, ValidFileParsesWithPiExpressionsAndDefaults) {
  const auto parsed = parseProblemText(kValid, kPath);
  const auto& spec = parsed.spec;
  ASSERT_EQ(spec.start.size(), 3);
  EXPECT_DOUBLE_EQ(spec.start[0], -M_PI / 4);
  EXPECT_DOUBLE_EQ(spec.goal[2], M_PI / 4);
  EXPECT_EQ(spec.trajectory.samples, 50);
  EXPECT_EQ(spec.trajectory.degree, 4);
  EXPECT_EQ(spec.trajectory.controlPoints, 20);
  EXPECT_FALSE(spec.trajectory.finalTime.free);
  EXPECT_DOUBLE_EQ(spec.trajectory.finalTime.value, 2.0);
  EXPECT_EQ(spec.solver, "slsqp");
  // Limits default to the URDF's <limit> tags.
  EXPECT_DOUBLE_EQ(spec.limits.effort[1], 480.0);
  EXPECT_DOUBLE_EQ(spec.limits.velocity[1], 6.3);
  EXPECT_DOUBLE_EQ(spec.limits.upper[2], 3 * M_PI / 4);
  EXPECT_EQ(spec.name, "test_problem");
}

TEST(TasksProblemFile, OverridesReplaceKeysBeforeValidation) {
  const auto parsed =
      parseProblemText(kValid, kPath,
                       {"trajectory.samples=200", "solver.backend=ipopt",
                        "solver.options.ipopt.mu_strategy=adaptive",
                        "trajectory.final_time={free: true, initial: 1.0, min: 0.1, max: 3}"});
  EXPECT_EQ(parsed.spec.trajectory.samples, 200);
  EXPECT_EQ(parsed.spec.solver, "ipopt");
  EXPECT_EQ(parsed.spec.solverOptions.backendOptions.at("ipopt.mu_strategy"), "adaptive");
  EXPECT_TRUE(parsed.spec.trajectory.finalTime.free);
  EXPECT_DOUBLE_EQ(parsed.spec.trajectory.finalTime.upper, 3.0);
}

TEST(TasksProblemFile, LimitOverridesApplyPerJoint) {
  const auto parsed =
      parseProblemText(kValid + "limits:\n  elbow: {effort: 100, velocity: 5}\n", kPath);
  EXPECT_DOUBLE_EQ(parsed.spec.limits.effort[2], 100.0);
  EXPECT_DOUBLE_EQ(parsed.spec.limits.velocity[2], 5.0);
  EXPECT_DOUBLE_EQ(parsed.spec.limits.effort[0], 415.0);
}

TEST(TasksProblemFile, AccelerationAndJerkLimitsPerJoint) {
  const auto parsed =
      parseProblemText(kValid + "limits:\n  elbow: {acceleration: 40, jerk: 2e3}\n", kPath);
  EXPECT_DOUBLE_EQ(parsed.spec.limits.acceleration[2], 40.0);
  EXPECT_DOUBLE_EQ(parsed.spec.limits.jerk[2], 2000.0);
  EXPECT_TRUE(std::isinf(parsed.spec.limits.acceleration[0]));
  EXPECT_TRUE(std::isinf(parsed.spec.limits.jerk[1]));
}

TEST(TasksProblemFile, JerkLimitMustBePositive) {
  expectInputError(kValid + "limits:\n  elbow: {jerk: -5}\n", {"limits.elbow.jerk"});
  expectInputError(kValid + "limits:\n  elbow: {acceleration: 0}\n", {"limits.elbow.acceleration"});
}

TEST(TasksProblemFile, JerkLimitNeedsDegreeThree) {
  expectInputError(replace(kValid, "samples: 50", "samples: 50\n  degree: 2") +
                       "limits:\n  elbow: {jerk: 100}\n",
                   {"limits.elbow.jerk", "degree 3"});
}

// Goal poses for the paper arm's forearm link.
constexpr const char* kHandLink = "forearm";
const std::string kJointGoal = "goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4}";

TEST(TasksProblemFile, GoalPoseOfAnUnknownLink) {
  expectInputError(replace(kValid, kJointGoal, "goal: {link: no_such_link, position: [0, 0, 0]}"),
                   {"goal.link", "no_such_link"});
}

TEST(TasksProblemFile, GoalPoseOutOfReach) {
  expectInputError(replace(kValid, kJointGoal,
                           "goal: {link: " + std::string(kHandLink) + ", position: [5, 0, 0]}"),
                   {"goal.position", "cannot reach", kHandLink});
}

TEST(TasksProblemFile, GoalPoseReachedByInverseKinematics) {
  // The forearm point's position at q* is reachable; the guess's q(t_f) must reach it.
  const auto joint = parseProblemText(kValid, kPath);
  const pemo::multibody::Model& model = joint.model;
  pemo::multibody::Data data(model);
  pemo::multibody::FrameKinematics kin(model);
  pemo::multibody::BodyFrame frame = model.linkFrame(kHandLink);
  frame.placement = frame.placement * Eigen::Translation3d(0, 0, -0.3);
  const Eigen::Vector3d qStar(0.5, 0.1, 0.5);
  pemo::multibody::computeFrameJacobian(model, data, frame, qStar, kin);
  const Eigen::Vector3d p = kin.pose.translation();
  char position[128];
  std::snprintf(position, sizeof position, "[%.17g, %.17g, %.17g]", p.x(), p.y(), p.z());
  const auto parsed =
      parseProblemText(replace(kValid, kJointGoal,
                               "goal: {link: " + std::string(kHandLink) +
                                   ", point: [0, 0, -0.3], position: " + position + "}"),
                       kPath);
  ASSERT_TRUE(parsed.spec.hasGoalPose);
  EXPECT_EQ(parsed.spec.goalPose.link, kHandLink);
  pemo::multibody::computeFrameJacobian(model, data, frame, parsed.spec.goal, kin);
  EXPECT_LT((kin.pose.translation() - p).norm(), 1e-10);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GE(parsed.spec.goal[i], parsed.spec.limits.lower[i]);
    EXPECT_LE(parsed.spec.goal[i], parsed.spec.limits.upper[i]);
  }
}

const std::string kJointStart = "start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}";

// The position [m] of the forearm point 0.3 m down the forearm at @p q.
Eigen::Vector3d handAt(const pemo::multibody::Model& model, const Eigen::VectorXd& q) {
  pemo::multibody::Data data(model);
  pemo::multibody::FrameKinematics kin(model);
  pemo::multibody::BodyFrame frame = model.linkFrame(kHandLink);
  frame.placement = frame.placement * Eigen::Translation3d(0, 0, -0.3);
  pemo::multibody::computeFrameJacobian(model, data, frame, q, kin);
  return kin.pose.translation();
}

// The same printed exactly, for a problem file.
std::string handPosition(const pemo::multibody::Model& model, const Eigen::VectorXd& q) {
  const Eigen::Vector3d p = handAt(model, q);
  char position[128];
  std::snprintf(position, sizeof position, "[%.17g, %.17g, %.17g]", p.x(), p.y(), p.z());
  return position;
}

TEST(TasksProblemFile, StartPoseReachedByInverseKinematicsAndHeld) {
  const auto joint = parseProblemText(kValid, kPath);
  const pemo::multibody::Model& model = joint.model;
  const std::string from = handPosition(model, Eigen::Vector3d(-0.6, 0.2, 0.3));
  const std::string startPose =
      "start: {link: " + std::string(kHandLink) + ", point: [0, 0, -0.3], position: " + from + "}";
  const auto parsed = parseProblemText(replace(kValid, kJointStart, startPose), kPath);
  ASSERT_TRUE(parsed.spec.hasStartPose);
  EXPECT_FALSE(parsed.spec.hasGoalPose);
  EXPECT_EQ(parsed.spec.startPose.link, kHandLink);
  const Eigen::Vector3d q0(-0.6, 0.2, 0.3);
  EXPECT_LT((handAt(model, parsed.spec.start) - handAt(model, q0)).norm(), 1e-10);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GE(parsed.spec.start[i], parsed.spec.limits.lower[i]);
    EXPECT_LE(parsed.spec.start[i], parsed.spec.limits.upper[i]);
  }
  EXPECT_TRUE(parsed.spec.goal.isApprox(joint.spec.goal)) << "the joint goal is kept";

  // Both ends poses: the goal's inverse kinematics starts from the start's solution.
  const std::string to = handPosition(model, Eigen::Vector3d(0.7, 0.1, 0.6));
  const auto both = parseProblemText(replace(replace(kValid, kJointStart, startPose), kJointGoal,
                                             "goal: {link: " + std::string(kHandLink) +
                                                 ", point: [0, 0, -0.3], position: " + to + "}"),
                                     kPath);
  ASSERT_TRUE(both.spec.hasStartPose && both.spec.hasGoalPose);
  EXPECT_LT((handAt(model, both.spec.start) - handAt(model, q0)).norm(), 1e-10);
  EXPECT_LT((handAt(model, both.spec.goal) - handAt(model, Eigen::Vector3d(0.7, 0.1, 0.6))).norm(),
            1e-10);
  EXPECT_LT(pemo::tasks::poseError(model, both.spec.goalPose, both.spec.goal).position, 1e-10);
}

TEST(TasksProblemFile, StartPoseBadInput) {
  expectInputError(replace(kValid, kJointStart, "start: {link: no_such_link, position: [0, 0, 0]}"),
                   {"start.link", "no_such_link"});
  expectInputError(replace(kValid, kJointStart,
                           "start: {link: " + std::string(kHandLink) + ", position: [5, 0, 0]}"),
                   {"start.position", "cannot reach", kHandLink});
  expectInputError(replace(kValid, kJointStart,
                           "start: {link: " + std::string(kHandLink) +
                               ", position: [0, 0, 0], guess: [0, 0, 9]}"),
                   {"start.guess", "elbow", "outside its limits"});
  expectInputError(replace(kValid, kJointStart,
                           "start: {link: " + std::string(kHandLink) +
                               ", position: [0, 0, 0], orientation: {rpy: [0, 0]}}"),
                   {"start.orientation.rpy", "3 numbers"});
  expectInputError(
      replace(kValid, kJointStart,
              "start: {link: " + std::string(kHandLink) + ", position: [0, 0, 0], speed: 1}"),
      {"start", "speed"});
}

TEST(TasksProblemFile, JointViaPointsGiveSomeJointsAndShapeTheGuess) {
  const auto parsed = parseProblemText(
      kValid + "via_points:\n  - {q: {elbow: 1.0}, time: 0.25, tolerance: 0.01}\n", kPath);
  ASSERT_EQ(parsed.spec.viaPoints.size(), 1u);
  const auto& via = parsed.spec.viaPoints[0];
  EXPECT_TRUE(via.isJoints());
  EXPECT_DOUBLE_EQ(via.q[2], 1.0);
  EXPECT_TRUE(std::isnan(via.q[0]) && std::isnan(via.q[1])) << "the others are free";
  EXPECT_DOUBLE_EQ(via.jointTolerance, 0.01);
  // The guess passes through the given joint and the straight line for the others.
  ASSERT_EQ(parsed.spec.supports.size(), 1u);
  const auto& support = parsed.spec.supports[0];
  EXPECT_DOUBLE_EQ(support.time, 0.25);
  EXPECT_DOUBLE_EQ(support.q[2], 1.0);
  const Eigen::VectorXd line = parsed.spec.start + 0.25 * (parsed.spec.goal - parsed.spec.start);
  EXPECT_DOUBLE_EQ(support.q[0], line[0]);
  EXPECT_DOUBLE_EQ(support.q[1], line[1]);
}

// Via points without a time: free, their guesses evenly spaced between the given neighbours'
// times (0 and 1 at the ends), and the initial guess passes through them there.
TEST(TasksProblemFile, ViaPointsWithoutATimeAreFreeAndSpacedBetweenTheirNeighbours) {
  const auto parsed = parseProblemText(kValid +
                                           "via_points:\n  - {q: {elbow: 1.0}}\n"
                                           "  - {q: {elbow: 1.2}, time: 0.6}\n"
                                           "  - {q: {elbow: 1.1}}\n  - {q: {elbow: 0.9}}\n",
                                       kPath);
  const auto& vias = parsed.spec.viaPoints;
  ASSERT_EQ(vias.size(), 4u);
  EXPECT_TRUE(vias[0].freeTime);
  EXPECT_FALSE(vias[1].freeTime);
  EXPECT_DOUBLE_EQ(vias[0].time, 0.3);
  EXPECT_DOUBLE_EQ(vias[1].time, 0.6);
  EXPECT_DOUBLE_EQ(vias[2].time, 0.6 + 0.4 / 3);
  EXPECT_DOUBLE_EQ(vias[3].time, 0.6 + 0.8 / 3);
  ASSERT_EQ(parsed.spec.supports.size(), 4u);
  EXPECT_DOUBLE_EQ(parsed.spec.supports[0].time, 0.3);
  EXPECT_DOUBLE_EQ(parsed.spec.supports[0].q[2], 1.0);
}

TEST(TasksProblemFile, FreeViaPointBadInput) {
  // No room of 0.01 on each side between two given times (or given times out of order).
  expectInputError(kValid +
                       "via_points:\n  - {q: {elbow: 1}, time: 0.5}\n  - {q: {elbow: 1}}\n"
                       "  - {q: {elbow: 1.1}, time: 0.515}\n",
                   {"via_points[1]", "no room"});
  expectInputError(kValid +
                       "via_points:\n  - {q: {elbow: 1}, time: 0.6}\n  - {q: {elbow: 1}}\n"
                       "  - {q: {elbow: 1.1}, time: 0.4}\n",
                   {"via_points[1]", "no room"});
  // Its guess falls on a support point's time.
  expectInputError(kValid +
                       "support_points:\n  - {time: 0.5, q: [0, 0.5, 0.5]}\n"
                       "via_points:\n  - {q: {elbow: 1}}\n",
                   {"via_points[0]", "initial time 0.5", "give it a time"});
  // The support limit (control_points - 6) counts the free ones too.
  expectInputError(kValid + "via_points:\n  - {q: {elbow: 1}}\n  - {q: {elbow: 1}}\n",
                   {"via_points", "2 support points", "at most 1"},
                   {"trajectory.control_points=7"});
}

TEST(TasksProblemFile, ViaPointBadInput) {
  expectInputError(kValid + "via_points:\n  - {q: {nope: 1.0}, time: 0.5}\n",
                   {"via_points[0].q.nope", "unknown joint"});
  expectInputError(kValid + "via_points:\n  - {q: {elbow: 9}, time: 0.5}\n",
                   {"via_points[0].q", "elbow", "outside its limits"});
  expectInputError(kValid + "via_points:\n  - {q: {}, time: 0.5}\n",
                   {"via_points[0].q", "at least one"});
  expectInputError(kValid + "via_points:\n  - {q: {elbow: 1}, time: 0.5, tolerance: -1}\n",
                   {"via_points[0].tolerance", ">= 0"});
  expectInputError(kValid + "via_points:\n  - {q: {elbow: 1}, link: forearm, time: 0.5}\n",
                   {"via_points[0]", "link"});
  expectInputError(kValid + "via_points:\n  - {q: {elbow: 1}, time: 1.5}\n",
                   {"via_points[0].time", "(0, 1)"});
  expectInputError(kValid +
                       "via_points:\n  - {link: forearm, position: [0, 0, 0], time: 0.5, "
                       "orientation: {rpy: [0, 0, 0]}, tolerance: {orientation: 2}}\n",
                   {"via_points[0].tolerance.orientation", "pi/2"});
  expectInputError(kValid + "via_points:\n  - {link: forearm, position: [5, 0, 0], time: 0.5}\n",
                   {"via_points[0].position", "cannot reach"});
}

TEST(TasksProblemFile, WorkspaceBoundsParse) {
  const auto parsed = parseProblemText(
      kValid +
          "workspace:\n  - {link: forearm, point: [0, 0, -0.3], plane: {point: [0, 0, -2], "
          "normal: [0, 0, 2]}}\n  - {link: forearm, box: {min: [~, -3, ~], max: [3, 3, 3]}}\n",
      kPath);
  ASSERT_EQ(parsed.spec.workspace.size(), 2u);
  EXPECT_FALSE(parsed.spec.workspace[0].box);
  EXPECT_DOUBLE_EQ(parsed.spec.workspace[0].normal.z(), 1.0);
  EXPECT_DOUBLE_EQ(parsed.spec.workspace[0].offset, -2.0);
  EXPECT_TRUE(parsed.spec.workspace[1].box);
  EXPECT_TRUE(std::isinf(parsed.spec.workspace[1].lower.x()));
  EXPECT_DOUBLE_EQ(parsed.spec.workspace[1].lower.y(), -3.0);
}

TEST(TasksProblemFile, WorkspaceBadEntries) {
  expectInputError(
      kValid + "workspace:\n  - {link: nope, plane: {point: [0, 0, 0], normal: [0, 0, 1]}}\n",
      {"workspace[0].link", "nope"});
  // The start's hand is below z = 0 (the shoulder is at 0.4 m, the arm 0.6 m long and hanging).
  expectInputError(kValid +
                       "workspace:\n  - {link: forearm, point: [0, 0, -0.3], plane: {point: "
                       "[0, 0, 0.5], normal: [0, 0, 1]}}\n",
                   {"workspace[0]", "outside"});
  expectInputError(
      kValid + "workspace:\n  - {link: forearm, plane: {point: [0, 0, 0], normal: [0, 0, 0]}}\n",
      {"workspace[0].plane.normal"});
  expectInputError(kValid + "workspace:\n  - {link: forearm}\n", {"workspace[0]", "plane"});
}

TEST(TasksProblemFile, GoalPoseOrientationNeedsOneForm) {
  expectInputError(replace(kValid, kJointGoal,
                           "goal: {link: " + std::string(kHandLink) +
                               ", position: [0, 0, 0], orientation: {rpy: [0, 0, 0], "
                               "quaternion: [1, 0, 0, 0]}}"),
                   {"goal.orientation"});
}

TEST(TasksProblemFile, NotYamlNamesTheLine) {
  expectInputError("model: [unclosed\n", {"not valid YAML"});
}

// Found by fuzz_problem_file: a byte 0xFF in a cost parameter reached the JSON writer, which
// threw a non-pemo exception (the CLI's "internal error").
TEST(TasksProblemFile, NotUtf8NamesTheLine) {
  const std::string bad =
      replace(kValid, "plugin: joint_load", "plugin: joint_load\n  parameters: {joint: \"\xFF\"}");
  expectInputError(bad, {"test_problem.yaml:10:", "0xFF", "not valid UTF-8"});
  expectInputError(kValid, {"override 2", "0xC3", "not valid UTF-8"},
                   {"trajectory.samples=40", "name=caf\xC3"});
}

TEST(TasksProblemFile, DuplicateKeysAreRefusedWithBothLines) {
  expectInputError(kValid + "trajectory:\n  samples: 9\n",
                   {"test_problem.yaml:10: trajectory: duplicate key (first at line 3)"});
  expectInputError(replace(kValid, "  final_time: 2.0", "  final_time: 2.0\n  samples: 60"),
                   {":6: trajectory.samples: duplicate key (first at line 4)"});
  expectInputError(kValid + "cost:\n  plugin: joint_load\n", {"cost: duplicate key"});
  // Inside a list of mappings, and in a flow mapping on one line.
  expectInputError(kValid + "support_points:\n  - {t: 0.5, t: 0.6}\n",
                   {"support_points[0].t: duplicate key (first at line 11, column 6; again at "
                    "column 14)"});
  // The same key in different mappings, and an alias, are fine.
  EXPECT_NO_THROW(parseProblemText(replace(kValid, "start: {", "start: &s {") +
                                       "limits:\n  elbow: {effort: 100}\n"
                                       "  shoulder_flexion: {effort: 100}\n",
                                   kPath));
}

TEST(TasksProblemFile, UnknownTopLevelKey) {
  expectInputError(kValid + "colour: blue\n", {"colour", "unknown key"});
}

TEST(TasksProblemFile, UnknownNestedKeyNamesThePath) {
  expectInputError(replace(kValid, "  samples: 50", "  sample: 50"),
                   {"trajectory.sample", "unknown key"});
}

TEST(TasksProblemFile, WrongTypeNamesThePath) {
  expectInputError(replace(kValid, "samples: 50", "samples: many"),
                   {"trajectory.samples", "integer"});
  expectInputError(replace(kValid, "final_time: 2.0", "final_time: soon"),
                   {"trajectory.final_time", "number"});
}

TEST(TasksProblemFile, WrongSizeOfAJointList) {
  expectInputError(
      replace(kValid, "start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}",
              "start: [0, 0]"),
      {"start", "expected 3 values"});
}

TEST(TasksProblemFile, UnknownJointName) {
  expectInputError(replace(kValid, "elbow: pi/4}", "wrist: pi/4}"),
                   {"goal.wrist", "unknown joint"});
}

TEST(TasksProblemFile, MissingJoint) {
  expectInputError(replace(kValid, ", elbow: pi/4}", "}"), {"goal", "missing joint 'elbow'"});
}

TEST(TasksProblemFile, StartOutsideTheLimits) {
  expectInputError(
      replace(kValid, "start: {shoulder_flexion: -pi/4", "start: {shoulder_flexion: -2"),
      {"start", "shoulder_flexion", "outside its limits"});
}

TEST(TasksProblemFile, EmptyFeasibleSetFromLimitOverrides) {
  expectInputError(kValid + "limits:\n  elbow: {lower: 1.0, upper: 0.5}\n",
                   {"limits.elbow", "empty"});
}

TEST(TasksProblemFile, ResourceCapOnSamples) {
  expectInputError(replace(kValid, "samples: 50", "samples: 100000000"),
                   {"trajectory.samples", "resource cap"});
}

TEST(TasksProblemFile, FinalTimeOverTheCap) {
  expectInputError(replace(kValid, "final_time: 2.0", "final_time: 1e5"),
                   {"trajectory.final_time", "final time 1e5 s is over the cap"});
}

// 1e308 is finite but overflows products in the dynamics; every number has one cap.
TEST(TasksProblemFile, HugeNumbersAreRefused) {
  expectInputError(kValid + "limits: {elbow: {effort: 1e308}}\n",
                   {"limits.elbow.effort", "'1e308' is beyond the magnitude cap of 1e+09"});
  expectInputError(replace(kValid, "final_time: 2.0", "final_time: 1e308"),
                   {"trajectory.final_time", "magnitude cap"});
  EXPECT_NO_THROW(parseProblemText(kValid + "limits: {elbow: {effort: 1e9}}\n", kPath));
}

// yaml-cpp refuses deep nesting itself, but only says "bad file".
TEST(TasksProblemFile, DeepNestingIsNamed) {
  expectInputError("model: " + std::string(600, '[') + std::string(600, ']') + "\n",
                   {"not valid YAML", "levels deep"});
  expectInputError(kValid, {"override", "levels deep"},
                   {"start=" + std::string(600, '[') + std::string(600, ']')});
}

TEST(TasksProblemFile, ContinuousJointCannotHavePositionLimits) {
  const std::string geared = std::string(PEMO_SOURCE_DIR) + "/tests/multibody/urdf/geared_arm.urdf";
  const std::string problem = "model: {urdf: " + geared +
                              "}\nstart: [0, 0, 0]\ngoal: [0.5, 0.5, 0.1]\ncost: {plugin: "
                              "joint_load}\nlimits:\n  yaw: {velocity: 2, effort: 5";
  EXPECT_NO_THROW(parseProblemText(problem + "}\n", kPath));
  expectInputError(problem + ", upper: 1}\n",
                   {"limits.yaw.upper", "joint 'yaw' is continuous", "no position limits"});
}

// With zero end acceleration q̇ = q̈ = 0 at the start, so the drives must hold the arm there.
TEST(TasksProblemFile, TorqueLimitBelowTheStaticTorqueAtAForcedRest) {
  const std::string weak = kValid + "limits: {shoulder_flexion: {effort: 5}}\n";
  EXPECT_NO_THROW(parseProblemText(weak, kPath)) << "q̈(0) is free: not provably infeasible";
  expectInputError(weak, {"start", "joint 'shoulder_flexion' needs", "effort limit 5 N m"},
                   {"trajectory.zero_end_acceleration=true"});
  EXPECT_NO_THROW(parseProblemText(
      weak, kPath, {"trajectory.zero_end_acceleration=true", "constraints.torque=false"}));
}

TEST(TasksProblemFile, DegreeOneCannotHaveZeroEndAcceleration) {
  expectInputError(replace(kValid, "  samples: 50", "  samples: 50\n  degree: 1"),
                   {"trajectory.degree"});
}

TEST(TasksProblemFile, NonScalarKey) {
  expectInputError(kValid + "limits: {[elbow]: {effort: 1}}\n", {"limits", "text key"});
}

TEST(TasksProblemFile, CyclicOrHugeParametersAreRefused) {
  expectInputError(replace(kValid, "  plugin: joint_load\n",
                           "  plugin: joint_load\n  parameters: &a {x: [*a, *a]}\n"),
                   {"cost.parameters"});
}

// Torque rows are dense in the joints: 7 joints x 99999 samples x degree 7 is over the cap.
TEST(TasksProblemFile, SamplesTimesJointsOverTheJacobianCap) {
  const std::string panda = std::string(PEMO_SOURCE_DIR) + "/tests/tasks/panda_problem.yaml";
  try {
    pemo::tasks::parseProblemFile(panda, {"trajectory.samples=99999", "trajectory.degree=7"});
    ADD_FAILURE() << "no error";
  } catch (const pemo::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("panda_problem.yaml"), std::string::npos) << message;
    EXPECT_NE(message.find("trajectory.samples"), std::string::npos) << message;
    EXPECT_NE(message.find("resource cap"), std::string::npos) << message;
  }
}

TEST(TasksProblemFile, TooFewControlPoints) {
  expectInputError(replace(kValid, "  samples: 50", "  samples: 50\n  control_points: 4"),
                   {"trajectory.control_points"});
}

TEST(TasksProblemFile, UnknownBackendListsTheKnownOnes) {
  expectInputError(kValid + "solver:\n  backend: snopt\n", {"solver.backend", "snopt", "slsqp"});
}

TEST(TasksProblemFile, UnknownSolverOption) {
  expectInputError(kValid + "solver:\n  options: {tolernce: 1e-6}\n",
                   {"solver.options.tolernce", "unknown solver option"});
  expectInputError(kValid + "solver:\n  backend: ipopt\n  options: {ipopt.no_such_option: 1}\n",
                   {"solver.options", "no_such_option"});
}

TEST(TasksProblemFile, MissingCost) {
  expectInputError(replace(kValid, "cost:\n  plugin: joint_load\n", ""), {"missing key 'cost'"});
}

TEST(TasksProblemFile, SupportTimeOutsideTheOpenInterval) {
  expectInputError(kValid + "support_points:\n  - {time: 1.0, q: [0, 0, 0]}\n",
                   {"support_points[0].time", "(0, 1)"});
}

TEST(TasksProblemFile, MissingUrdfNamesThePath) {
  expectInputError(replace(kValid, "urdf: humanoid_arm.urdf", "urdf: nowhere.urdf"),
                   {"model.urdf", "nowhere.urdf"});
}

TEST(TasksProblemFile, MalformedOverride) {
  expectInputError(kValid, {"override", "key.path=value"}, {"trajectory.samples"});
}

TEST(TasksProblemFile, CostParametersBecomeTypedJson) {
  const auto parsed = parseProblemText(
      replace(
          kValid, "  plugin: joint_load\n",
          "  plugin: joint_load\n  parameters: {joint: elbow, weights: [1, 2, 3, 4, 5, 6, pi]}\n"),
      kPath);
  EXPECT_NE(parsed.spec.cost.parametersJson.find("\"joint\":\"elbow\""), std::string::npos)
      << parsed.spec.cost.parametersJson;
  EXPECT_NE(parsed.spec.cost.parametersJson.find("3.14159"), std::string::npos)
      << parsed.spec.cost.parametersJson;
}

}  // namespace
