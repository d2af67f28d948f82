// `pemo inspect` and `pemo dynamics` run as a user would: their JSON is checked against the
// library called in-process and against physical identities, their errors for exit status 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "pemo/multibody/urdf.hpp"
#include "run_command.hpp"

namespace {

using nlohmann::json;
using pemo::test::lineCount;
using pemo::test::runPemo;

const std::string kArm = std::string(PEMO_SOURCE_DIR) + "/tests/multibody/urdf/geared_arm.urdf";

std::string robot(const std::string& name) {
  return std::string(PEMO_ROBOTS_DIR) + "/" + name + ".urdf";
}

json runJson(const std::vector<std::string>& args) {
  const auto r = runPemo(args);
  EXPECT_EQ(r.exitStatus, 0) << r.err;
  return json::parse(r.out);
}

void expectInputError(const std::vector<std::string>& args, const std::string& named) {
  const auto r = runPemo(args);
  EXPECT_EQ(r.exitStatus, 2) << r.out << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(CliMultibody, InspectDescribesTheLoadedModel) {
  const json out = runJson({"inspect", kArm});
  const auto model = pemo::multibody::loadUrdf(kArm);
  EXPECT_EQ(out["source"], kArm);
  EXPECT_EQ(out["root"], "base");
  ASSERT_EQ(out["nq"], model.nq());
  ASSERT_EQ(out["joints"].size(), static_cast<std::size_t>(model.nq()));
  for (int i = 0; i < model.nq(); ++i) {
    const json& j = out["joints"][static_cast<std::size_t>(i)];
    const auto& mj = model.joints[static_cast<std::size_t>(i)];
    EXPECT_EQ(j["name"], mj.name);
    EXPECT_EQ(j["body"]["mass"].get<double>(), mj.body.mass);
    EXPECT_EQ(j["actuator"]["gear_ratio"].get<double>(), mj.actuator.gearRatio);
    EXPECT_EQ(j["actuator"]["rotor_inertia"].get<double>(), mj.actuator.rotorInertia);
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(j["axis"][static_cast<std::size_t>(k)].get<double>(), mj.axis(k));
  }
  EXPECT_EQ(out["joints"][0]["type"], "continuous");
  EXPECT_TRUE(out["joints"][0]["parent"].is_null());
  EXPECT_TRUE(out["joints"][0]["limits"]["effort"].is_null());  // unbounded
  EXPECT_EQ(out["joints"][1]["parent"], "yaw");
  EXPECT_EQ(out["joints"][2]["type"], "prismatic");
  EXPECT_DOUBLE_EQ(out["moving_mass"].get<double>(), 2.0 + 1.5 + 0.5 + 0.25);
  // The shoulder's origin rpy round-trips the URDF's rpy="0.2 0 0".
  EXPECT_NEAR(out["joints"][1]["origin"]["rpy"][0].get<double>(), 0.2, 1e-15);
}

TEST(CliMultibody, InspectLocksAHumanoidDownToAnArm) {
  const json out = runJson({"inspect", robot("romeo_small"), "--active",
                            "LShoulderPitch,LShoulderYaw,LElbowRoll,LElbowYaw,LWristRoll,LWristYaw,"
                            "LWristPitch",
                            "--lock", "TrunkYaw=0.3"});
  EXPECT_EQ(out["nq"], 7);
  EXPECT_EQ(out["locked"].size(), 24u);
  EXPECT_EQ(out["locked"]["TrunkYaw"].get<double>(), 0.3);
  EXPECT_EQ(out["joints"][0]["name"], "LShoulderPitch");
}

TEST(CliMultibody, DynamicsAtRestCarriesTheWeight) {
  // Static: the first joint's frame is level (no rotation at its origin), so the parent holds
  // the whole moving mass against gravity: f = (0, 0, m g).
  const json out = runJson({"dynamics", kArm, "--q", "yaw=0.4,shoulder=-0.3,slide=0.05"});
  const double mass = 2.0 + 1.5 + 0.5 + 0.25;
  const json& w = out["wrench"]["yaw"];
  EXPECT_NEAR(w[0].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(w[1].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(w[2].get<double>(), mass * 9.81, 1e-12);
  EXPECT_NEAR(out["tau"]["yaw"].get<double>(), 0.0, 1e-12);  // gravity has no moment about z
  EXPECT_EQ(out["joints"], json({"yaw", "shoulder", "slide"}));
}

TEST(CliMultibody, DynamicsAccelerationPartIsTheMassMatrix) {
  const std::vector<std::string> state = {"dynamics", kArm,
                                          "--q",      "yaw=0.4,shoulder=-0.3,slide=0.05",
                                          "--qd",     "yaw=1,shoulder=-2,slide=0.3"};
  std::vector<std::string> accelerated = state;
  accelerated.insert(accelerated.end(), {"--qdd", "yaw=0.5,shoulder=1.5,slide=-2"});
  const json base = runJson(state);
  const json acc = runJson(accelerated);
  const std::vector<std::string> names = {"yaw", "shoulder", "slide"};
  const double qdd[] = {0.5, 1.5, -2.0};
  for (std::size_t i = 0; i < 3; ++i) {
    double mqdd = 0.0;
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_DOUBLE_EQ(acc["mass_matrix"][i][k].get<double>(),
                       acc["mass_matrix"][k][i].get<double>());
      mqdd += acc["mass_matrix"][i][k].get<double>() * qdd[k];
    }
    const double dtau = acc["tau"][names[i]].get<double>() - base["tau"][names[i]].get<double>();
    EXPECT_NEAR(dtau, mqdd, 1e-12 * (1.0 + std::abs(mqdd))) << names[i];
  }
}

TEST(CliMultibody, DynamicsGravityOption) {
  const json out = runJson({"dynamics", kArm, "--q", "shoulder=0.7", "--gravity", "0,0,0"});
  for (const auto& [name, tau] : out["tau"].items()) EXPECT_EQ(tau.get<double>(), 0.0) << name;
}

TEST(CliMultibody, DynamicsUnknownJointExitsTwo) {
  expectInputError({"dynamics", kArm, "--q", "elbow=1"}, "'elbow'");
}

TEST(CliMultibody, DynamicsLockedJointGivenAsStateExitsTwo) {
  expectInputError({"dynamics", kArm, "--lock", "slide=0.05", "--qd", "slide=1"}, "'slide'");
}

TEST(CliMultibody, DynamicsMalformedValueExitsTwo) {
  expectInputError({"dynamics", kArm, "--q", "shoulder=abc"}, "shoulder=abc");
}

TEST(CliMultibody, UnknownLockedJointExitsTwo) {
  expectInputError({"inspect", kArm, "--lock", "wrist=0"}, "'wrist'");
}

TEST(CliMultibody, MissingFileExitsTwo) {
  expectInputError({"inspect", "/nonexistent/arm.urdf"}, "/nonexistent/arm.urdf");
}

TEST(CliMultibody, MimicJointMustBeLocked) {
  expectInputError({"dynamics", robot("panda")}, "panda_finger_joint2");
  const json out = runJson({"dynamics", robot("panda"), "--lock", "panda_finger_joint2=0.01"});
  EXPECT_EQ(out["joints"].size(), 8u);
}

}  // namespace
