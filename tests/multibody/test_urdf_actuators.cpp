// Actuator data from ROS <transmission> and Drake tags, caller overrides, held rotors.
#include <gtest/gtest.h>

#include <sstream>

#include "pemo/core/error.hpp"
#include "pemo/core/log.hpp"
#include "pemo/multibody/urdf.hpp"
#include "test_urdf_xml.hpp"

namespace {

using namespace pemo::test;
using pemo::multibody::Actuator;
using pemo::multibody::LoadOptions;
using pemo::multibody::loadUrdfString;

const std::string kRosTransmission = R"(
<transmission name="t1">
  <type>transmission_interface/SimpleTransmission</type>
  <joint name="j1"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
  <actuator name="m1"><mechanicalReduction>50</mechanicalReduction></actuator>
</transmission>)";

const std::string kDrakeTransmission = R"(
<transmission type="SimpleTransmission" name="t2">
  <actuator name="m2">
    <drake:rotor_inertia value="1.5e-4"/>
    <drake:gear_ratio value="-100"/>
  </actuator>
  <joint name="j2"/>
  <mechanicalReduction>-100</mechanicalReduction>
</transmission>)";

TEST(UrdfActuators, DefaultIsADirectDriveWithoutRotor) {
  const auto model = loadUrdfString(twoLinkArm(), "a.urdf");
  EXPECT_EQ(model.joints[0].actuator.gearRatio, 1.0);
  EXPECT_EQ(model.joints[0].actuator.rotorInertia, 0.0);
}

TEST(UrdfActuators, RosMechanicalReductionGivesTheGearRatio) {
  const auto model = loadUrdfString(twoLinkArm(kRosTransmission), "a.urdf");
  EXPECT_EQ(model.joints[0].actuator.gearRatio, 50.0);
  EXPECT_EQ(model.joints[0].actuator.rotorInertia, 0.0);
  EXPECT_EQ(model.joints[1].actuator.gearRatio, 1.0);
}

TEST(UrdfActuators, DrakeTagsGiveRotorInertiaAndGearRatio) {
  const auto model = loadUrdfString(twoLinkArm(kDrakeTransmission), "a.urdf");
  EXPECT_EQ(model.joints[1].actuator.gearRatio, -100.0);
  EXPECT_EQ(model.joints[1].actuator.rotorInertia, 1.5e-4);
}

TEST(UrdfActuators, CallerOverridesWin) {
  LoadOptions options;
  options.actuators["j1"] = Actuator{2e-5, 80.0};
  const auto model = loadUrdfString(twoLinkArm(kRosTransmission), "a.urdf", options);
  EXPECT_EQ(model.joints[0].actuator.gearRatio, 80.0);
  EXPECT_EQ(model.joints[0].actuator.rotorInertia, 2e-5);
}

TEST(UrdfActuators, ConflictingGearRatiosNameTheTransmission) {
  const std::string conflict = R"(<transmission name="tc"><joint name="j1"/>
    <actuator name="m"><mechanicalReduction>50</mechanicalReduction>
    <drake:gear_ratio value="60"/></actuator></transmission>)";
  try {
    loadUrdfString(twoLinkArm(conflict), "a.urdf");
    FAIL();
  } catch (const pemo::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("'tc'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("conflicting"), std::string::npos) << e.what();
  }
}

TEST(UrdfActuators, ZeroGearRatioIsRejected) {
  const std::string zero = R"(<transmission name="tz"><joint name="j2"/>
    <actuator name="m"><mechanicalReduction>0</mechanicalReduction></actuator></transmission>)";
  EXPECT_THROW(loadUrdfString(twoLinkArm(zero), "a.urdf"), pemo::ModelError);
}

TEST(UrdfActuators, NegativeRotorInertiaIsRejected) {
  const std::string negative = R"(<transmission name="tn"><joint name="j2"/>
    <actuator name="m"><drake:rotor_inertia value="-1e-4"/></actuator></transmission>)";
  try {
    loadUrdfString(twoLinkArm(negative), "a.urdf");
    FAIL();
  } catch (const pemo::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("'j2'"), std::string::npos) << e.what();
  }
}

TEST(UrdfActuators, MalformedNumberIsRejected) {
  const std::string bad = R"(<transmission name="tb"><joint name="j2"/>
    <actuator name="m"><mechanicalReduction>fifty</mechanicalReduction></actuator></transmission>)";
  EXPECT_THROW(loadUrdfString(twoLinkArm(bad), "a.urdf"), pemo::ModelError);
}

TEST(UrdfActuators, TwoTransmissionsOnOneJointAreRejected) {
  try {
    loadUrdfString(twoLinkArm(kRosTransmission + R"(<transmission name="again"><joint name="j1"/>
      <actuator name="m"><mechanicalReduction>5</mechanicalReduction></actuator></transmission>)"),
                   "a.urdf");
    FAIL();
  } catch (const pemo::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("'j1'"), std::string::npos) << e.what();
  }
}

TEST(UrdfActuators, UnusableTransmissionsAreIgnoredWithAWarning) {
  const std::string unusable = R"(
    <transmission name="cut"><joint name="gone"/><actuator name="m">
      <mechanicalReduction>5</mechanicalReduction></actuator></transmission>
    <transmission name="onfixed"><joint name="tip"/><actuator name="m">
      <mechanicalReduction>5</mechanicalReduction></actuator></transmission>
    <transmission name="diff"><joint name="j1"/><joint name="j2"/>
      <actuator name="a1"><mechanicalReduction>-1</mechanicalReduction></actuator>
      <actuator name="a2"><mechanicalReduction>1</mechanicalReduction></actuator></transmission>)";
  std::ostringstream stream;
  pemo::Log log(pemo::Verbosity::Normal, stream);
  LoadOptions options;
  options.log = &log;
  const auto model = loadUrdfString(
      twoLinkArm(urdfFrame("tip") + urdfJoint("tip", "fixed", "l2", "tip") + unusable), "a.urdf",
      options);
  EXPECT_EQ(model.joints[0].actuator.gearRatio, 1.0);
  EXPECT_EQ(model.joints[1].actuator.gearRatio, 1.0);
  EXPECT_NE(stream.str().find("'cut'"), std::string::npos) << stream.str();
  EXPECT_NE(stream.str().find("'diff'"), std::string::npos) << stream.str();
  EXPECT_NE(stream.str().find("'onfixed'"), std::string::npos) << stream.str();
}

// A rotor of a held joint sits on the parent and turns with it: its axial inertia J_r a a^T
// joins the parent's body, so the arm's inertia about the held axis grows by exactly J_r.
TEST(UrdfActuators, HeldRotorJoinsTheParentBody) {
  const std::string rotor = R"(<transmission name="t2"><joint name="j2"/>
    <actuator name="m"><drake:rotor_inertia value="0.01"/><drake:gear_ratio value="30"/>
    </actuator></transmission>)";
  LoadOptions options;
  options.locked["j2"] = 0.0;
  const auto without = loadUrdfString(twoLinkArm(), "a.urdf", options);
  const auto with = loadUrdfString(twoLinkArm(rotor), "a.urdf", options);
  ASSERT_EQ(with.nq(), 1);
  Eigen::Matrix3d added = Eigen::Matrix3d::Zero();
  added(2, 2) = 0.01;
  EXPECT_TRUE(
      (with.joints[0].body.inertia - without.joints[0].body.inertia).isApprox(added, 1e-14));
  EXPECT_EQ(with.joints[0].body.mass, without.joints[0].body.mass);
}

TEST(UrdfActuators, InvalidOverrideIsAnInputError) {
  LoadOptions options;
  options.actuators["j1"] = Actuator{1e-4, 0.0};
  EXPECT_THROW(loadUrdfString(twoLinkArm(), "a.urdf", options), pemo::InputError);
  options.actuators["j1"] = Actuator{-1e-4, 10.0};
  EXPECT_THROW(loadUrdfString(twoLinkArm(), "a.urdf", options), pemo::InputError);
}

}  // namespace

namespace {

TEST(UrdfActuators, FixtureFileWithBothTagStyles) {
  const auto model = pemo::multibody::loadUrdf(std::string(PEMO_SOURCE_DIR) +
                                               "/tests/multibody/urdf/geared_arm.urdf");
  ASSERT_EQ(model.jointNames(), (std::vector<std::string>{"yaw", "shoulder", "slide"}));
  EXPECT_EQ(model.joints[0].actuator.gearRatio, 1.0);
  EXPECT_EQ(model.joints[1].actuator.gearRatio, 120.0);
  EXPECT_EQ(model.joints[1].actuator.rotorInertia, 0.0);
  EXPECT_EQ(model.joints[2].actuator.gearRatio, 30.0);
  EXPECT_EQ(model.joints[2].actuator.rotorInertia, 2.5e-5);
  EXPECT_DOUBLE_EQ(model.joints[2].body.mass, 0.75);  // slider + tool on the fixed mount
}

}  // namespace
