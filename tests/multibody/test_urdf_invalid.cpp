// One test per invalid input: the error's category, and a message naming file and element.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>

#include "pemo/core/error.hpp"
#include "pemo/multibody/urdf.hpp"
#include "test_urdf_xml.hpp"

namespace {

using namespace pemo::test;
using pemo::ErrorCategory;
using pemo::multibody::LoadOptions;
using pemo::multibody::loadUrdf;
using pemo::multibody::loadUrdfString;

const char* kSource = "bad.urdf";

void expectRejected(const std::string& xml, ErrorCategory category,
                    std::initializer_list<std::string> named, const LoadOptions& options = {}) {
  try {
    loadUrdfString(xml, kSource, options);
    ADD_FAILURE() << "accepted:\n" << xml;
  } catch (const pemo::Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.category(), category) << message;
    EXPECT_EQ(message.rfind(kSource, 0), 0u) << "does not start with the file: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
    for (const std::string& n : named) EXPECT_NE(message.find(n), std::string::npos) << message;
  }
}

// l1 carries the properties under test; it is the moving body of j1.
std::string withLink(const std::string& link) {
  return urdfRobot(urdfFrame("base") + link + urdfJoint("j1", "revolute", "base", "l1"));
}

std::string withJoint(const std::string& type, const std::string& body = "") {
  return urdfRobot(urdfFrame("base") + urdfLink("l1") + urdfJoint("j1", type, "base", "l1", body));
}

// --- files ---------------------------------------------------------------------------------

TEST(UrdfInvalid, MissingFile) {
  try {
    loadUrdf("/nonexistent/robot.urdf");
    FAIL();
  } catch (const pemo::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos);
  }
}

TEST(UrdfInvalid, DirectoryInsteadOfFile) {
  EXPECT_THROW(loadUrdf(std::filesystem::temp_directory_path().string()), pemo::InputError);
}

TEST(UrdfInvalid, OversizedFileIsRefusedBeforeReading) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("pemo_urdf_oversize_" +
                     std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".urdf");
  { std::ofstream(path.string()); }
  std::filesystem::resize_file(path, pemo::multibody::kMaxUrdfBytes + 1);  // sparse: no disk use
  try {
    loadUrdf(path.string());
    ADD_FAILURE();
  } catch (const pemo::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("16 MiB"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(UrdfInvalid, OversizedString) {
  expectRejected(std::string(pemo::multibody::kMaxUrdfBytes + 1, ' '), ErrorCategory::Input,
                 {"16 MiB"});
}

TEST(UrdfInvalid, NotXml) {
  expectRejected("this is not a robot", ErrorCategory::Model, {"XML"});
  expectRejected("<robot name='x'><link name='a'></robot>", ErrorCategory::Model, {"XML"});
}

// TinyXML would carry the bytes into the names, which no JSON writer accepts (`pemo inspect`).
TEST(UrdfInvalid, NotUtf8NamesTheLine) {
  const std::string xml = withLink(urdfLink("l1"));
  const std::string bad = "<!-- caf\xE9 in Latin-1 -->\n" + xml;
  expectRejected(bad, ErrorCategory::Model, {"bad.urdf:1:", "0xE9", "UTF-8"});
  std::string name = xml;
  name.replace(name.find("\"j1\""), 4, "\"j\xFF\"");
  expectRejected(name, ErrorCategory::Model, {"0xFF", "UTF-8"});
}

TEST(UrdfInvalid, XmlButNotUrdf) {
  expectRejected("<?xml version='1.0'?><sdf/>", ErrorCategory::Model, {"<sdf>", "<robot>"});
}

// TinyXML recurses per level: 100k nested elements overflowed the stack (SIGSEGV) before the
// pre-scan refused them. The scan must see through comments, CDATA and quoted '>'.
TEST(UrdfInvalid, DeepNestingIsRefusedBeforeParsing) {
  const int n = 100000;
  std::string deep;
  for (int i = 0; i < n; ++i) deep += "<a>";
  for (int i = 0; i < n; ++i) deep += "</a>";
  expectRejected(urdfRobot(deep), ErrorCategory::Model, {"line 3", "nest deeper than 100"});
}

TEST(UrdfInvalid, NestingCapCountsOnlyElements) {
  const int cap = pemo::multibody::kMaxUrdfNesting;
  // robot + (cap - 1) levels is exactly the cap: accepted by the scan (then the missing link
  // is what the loader reports). Self-closed tags, comments, CDATA and quoted '>' add nothing.
  std::string open;
  std::string close;
  for (int i = 0; i < cap - 1; ++i) {
    open += "<a x=\"1>2\"><b/><!-- <c> --><![CDATA[<d>]]><?pi <e>?>";
    close += "</a>";
  }
  expectRejected(urdfRobot(open + close), ErrorCategory::Model, {"has no <link>"});
  expectRejected(urdfRobot(open + "<a>" + close + "</a>"), ErrorCategory::Model,
                 {"nest deeper than"});
}

TEST(UrdfInvalid, TooManyLinksAreRefusedBeforeParsing) {
  const int cap = pemo::multibody::kMaxUrdfLinks;
  std::string links;
  for (int i = 0; i <= cap; ++i) links += "<link name=\"l" + std::to_string(i) + "\"/>\n";
  expectRejected(urdfRobot(links), ErrorCategory::Model,
                 {"line " + std::to_string(cap + 3), "cap of 10000 <link>"});
}

// --- numbers and inertias --------------------------------------------------------------------

TEST(UrdfInvalid, NonFiniteMass) {
  expectRejected(withLink(urdfLink("l1", "nan")), ErrorCategory::Model, {"link 'l1'", "mass"});
}

TEST(UrdfInvalid, NonFiniteInertia) {
  expectRejected(
      withLink(urdfLink("l1", "1", R"(ixx="inf" iyy="1" izz="1" ixy="0" ixz="0" iyz="0")")),
      ErrorCategory::Model, {"link 'l1'", "ixx"});
}

TEST(UrdfInvalid, NonFiniteJointOrigin) {
  expectRejected(withJoint("revolute", R"(<origin xyz="0 1e999 0"/>)"), ErrorCategory::Model,
                 {"joint 'j1'", "xyz"});
}

// Finite but absurd: 1e308 overflowed the merged inertia to inf, which then passed the inertia
// check (comparisons with NaN are false) and reached the dynamics.
TEST(UrdfInvalid, HugeNumbersAreRefused) {
  expectRejected(withLink(urdfLink("l1", "1e308")), ErrorCategory::Model,
                 {"link 'l1'", "mass", "1e308", "1e+09"});
  expectRejected(
      withLink(urdfLink("l1", "1", R"(ixx="1e308" iyy="1" izz="1" ixy="0" ixz="0" iyz="0")")),
      ErrorCategory::Model, {"link 'l1'", "ixx"});
  expectRejected(withJoint("revolute", R"(<origin xyz="0 -1e10 0"/>)"), ErrorCategory::Model,
                 {"joint 'j1'", "xyz", "-1e10"});
  expectRejected(
      withJoint("revolute", R"(<limit lower="-1" upper="1" effort="1e308" velocity="1"/>)"),
      ErrorCategory::Model, {"joint 'j1'", "effort"});
}

TEST(UrdfInvalid, NumbersAtTheMagnitudeCapAreAccepted) {
  EXPECT_NO_THROW(loadUrdfString(
      withJoint("revolute", R"(<limit lower="-1e9" upper="1e9" effort="1e9" velocity="1"/>)"),
      kSource));
}

TEST(UrdfInvalid, NonFiniteLimit) {
  expectRejected(
      withJoint("revolute", R"(<limit lower="-1" upper="nan" effort="1" velocity="1"/>)"),
      ErrorCategory::Model, {"joint 'j1'", "upper"});
}

TEST(UrdfInvalid, MissingMassOnMovingBody) {
  expectRejected(withLink(urdfFrame("l1")), ErrorCategory::Model, {"joint 'j1'", "'l1'", "mass"});
}

TEST(UrdfInvalid, ZeroMassOnMovingBody) {
  expectRejected(withLink(urdfLink("l1", "0")), ErrorCategory::Model, {"joint 'j1'", "mass"});
}

TEST(UrdfInvalid, NegativeMass) {
  expectRejected(withLink(urdfLink("l1", "-2")), ErrorCategory::Model, {"link 'l1'", "negative"});
}

TEST(UrdfInvalid, InertiaNotPositive) {
  expectRejected(
      withLink(urdfLink("l1", "1", R"(ixx="-0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0")")),
      ErrorCategory::Model, {"link 'l1'", "positive"});
}

TEST(UrdfInvalid, InertiaIndefiniteThroughProducts) {
  // Diagonal fine, but ixy larger than the diagonal makes an eigenvalue negative.
  expectRejected(
      withLink(urdfLink("l1", "1", R"(ixx="0.1" iyy="0.1" izz="0.1" ixy="0.5" ixz="0" iyz="0")")),
      ErrorCategory::Model, {"link 'l1'", "positive"});
}

TEST(UrdfInvalid, InertiaBreaksTriangleInequality) {
  expectRejected(
      withLink(urdfLink("l1", "1", R"(ixx="0.1" iyy="0.1" izz="0.5" ixy="0" ixz="0" iyz="0")")),
      ErrorCategory::Model, {"link 'l1'", "triangle"});
}

TEST(UrdfInvalid, PointMassOnTheAxisMakesTheMassMatrixSingular) {
  // A point mass is a valid body, but one on its own joint's axis gives that joint nothing to
  // move: M is singular, and that is the error.
  const std::string pointMass = R"(ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0")";
  expectRejected(withLink(urdfLink("l1", "1", pointMass)), ErrorCategory::Model,
                 {"joint 'j1'", "mass matrix is singular", "rotor"});
  // Off the axis, or with a rotor, the same point mass loads.
  EXPECT_EQ(
      loadUrdfString(withLink(urdfLink("l1", "1", pointMass, R"(xyz="0 0.2 0")")), kSource).nq(),
      1);
  LoadOptions rotor;
  rotor.actuators["j1"] = pemo::multibody::Actuator{1e-4, 50.0};
  EXPECT_EQ(loadUrdfString(withLink(urdfLink("l1", "1", pointMass)), kSource, rotor).nq(), 1);
}

TEST(UrdfInvalid, SingularMassMatrixNamesTheJointDeepInAChain) {
  // j2's child is a point mass at j2's origin, on its axis; j1 moves it, j2 moves nothing.
  const std::string pointMass = R"(ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0")";
  expectRejected(urdfRobot(urdfFrame("base") + urdfLink("l1") + urdfLink("l2", "1", pointMass) +
                           urdfJoint("j1", "revolute", "base", "l1", R"(<axis xyz="0 0 1"/>)") +
                           urdfJoint("j2", "revolute", "l1", "l2",
                                     R"(<origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>)")),
                 ErrorCategory::Model, {"joint 'j2'", "singular"});
}

TEST(UrdfInvalid, EveryActiveMimicJointInOneMessage) {
  const std::string xml =
      urdfRobot(urdfFrame("base") + urdfLink("l1") + urdfLink("l2") + urdfLink("l3") +
                urdfJoint("j1", "revolute", "base", "l1", R"(<axis xyz="0 0 1"/>)") +
                urdfJoint("j2", "revolute", "l1", "l2",
                          R"(<origin xyz="0.5 0 0"/><axis xyz="0 0 1"/><mimic joint="j1"/>)") +
                urdfJoint("j3", "revolute", "l2", "l3",
                          R"(<origin xyz="0.5 0 0"/><axis xyz="0 0 1"/><mimic joint="j1"/>)"));
  expectRejected(xml, ErrorCategory::Model,
                 {"joints 'j2' (mimics 'j1'), 'j3'", "--lock j2=0,j3=0"});
  LoadOptions file;
  file.lockSyntax = pemo::multibody::LockSyntax::ProblemFile;
  try {
    loadUrdfString(xml, kSource, file);
    FAIL() << "active mimic joints were accepted";
  } catch (const pemo::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("model.locked: {j2: 0, j3: 0}"), std::string::npos)
        << e.what();
  }
}

TEST(UrdfInvalid, BadInertiaOfAStaticLinkIsIgnored) {
  // Links fixed to the root never move, so their inertia never enters the dynamics.
  const auto model = loadUrdfString(
      urdfRobot(urdfLink("base", "0", R"(ixx="0.1" iyy="0.1" izz="0.5" ixy="0" ixz="0" iyz="0")") +
                urdfLink("l1") + urdfJoint("j1", "revolute", "base", "l1")),
      kSource);
  EXPECT_EQ(model.nq(), 1);
}

// --- limits ----------------------------------------------------------------------------------

TEST(UrdfInvalid, LowerAboveUpper) {
  expectRejected(withJoint("revolute", R"(<limit lower="1" upper="-1" effort="1" velocity="1"/>)"),
                 ErrorCategory::Model, {"joint 'j1'", "lower"});
}

TEST(UrdfInvalid, ZeroEffortOnOptimizedJoint) {
  const std::string xml =
      withJoint("revolute", R"(<limit lower="-1" upper="1" effort="0" velocity="1"/>)");
  LoadOptions optimized;
  optimized.requireLimits = true;
  expectRejected(xml, ErrorCategory::Model, {"joint 'j1'", "effort"}, optimized);
  EXPECT_EQ(loadUrdfString(xml, kSource).nq(), 1);  // fine for dynamics alone
}

TEST(UrdfInvalid, NegativeVelocityOnOptimizedJoint) {
  LoadOptions optimized;
  optimized.requireLimits = true;
  expectRejected(
      withJoint("prismatic", R"(<limit lower="-1" upper="1" effort="1" velocity="-1"/>)"),
      ErrorCategory::Model, {"joint 'j1'", "velocity"}, optimized);
}

TEST(UrdfInvalid, LimitsOfHeldJointsAreNotRequired) {
  LoadOptions options;
  options.requireLimits = true;
  options.activeJoints = {"j1"};
  const auto model = loadUrdfString(
      twoLinkArm().replace(twoLinkArm().rfind(kLimit), std::string(kLimit).size(),
                           R"(<limit lower="-1" upper="1" effort="0" velocity="0"/>)"),
      kSource, options);
  EXPECT_EQ(model.nq(), 1);
}

// --- joint kinds -----------------------------------------------------------------------------

TEST(UrdfInvalid, FloatingJoint) {
  expectRejected(withJoint("floating"), ErrorCategory::Model, {"joint 'j1'", "floating"});
}

TEST(UrdfInvalid, PlanarJoint) {
  expectRejected(withJoint("planar"), ErrorCategory::Model, {"joint 'j1'", "planar"});
}

TEST(UrdfInvalid, UnknownJointType) {
  expectRejected(withJoint("screw"), ErrorCategory::Model, {"joint 'j1'", "screw"});
}

TEST(UrdfInvalid, ZeroAxis) {
  expectRejected(withJoint("revolute", R"(<axis xyz="0 0 0"/>)"), ErrorCategory::Model,
                 {"joint 'j1'", "axis"});
}

TEST(UrdfInvalid, MimicJointThatIsNotLocked) {
  const std::string xml =
      twoLinkArm().replace(twoLinkArm().rfind("</joint>"), 8, R"(<mimic joint="j1"/></joint>)");
  expectRejected(xml, ErrorCategory::Model, {"joint 'j2'", "mimic", "'j1'"});
  LoadOptions options;
  options.locked["j2"] = 0.1;
  EXPECT_EQ(loadUrdfString(xml, kSource, options).nq(), 1);
}

TEST(UrdfInvalid, RevoluteWithoutLimitReportsUrdfdomsReason) {
  // urdfdom refuses this itself; its reason must reach the exception, not only its console.
  expectRejected(urdfRobot(urdfFrame("base") + urdfLink("l1") +
                           R"(<joint name="j1" type="revolute"><parent link="base"/>)"
                           R"(<child link="l1"/></joint>)"),
                 ErrorCategory::Model, {"urdfdom", "j1"});
}

TEST(UrdfInvalid, NoMovableJoint) {
  expectRejected(
      urdfRobot(urdfFrame("base") + urdfLink("l1") + urdfJoint("f", "fixed", "base", "l1")),
      ErrorCategory::Model, {"no movable joint"});
}

// --- topology --------------------------------------------------------------------------------

TEST(UrdfInvalid, LinkWithTwoParents) {
  expectRejected(urdfRobot(urdfFrame("base") + urdfLink("a") + urdfLink("b") +
                           urdfJoint("ja", "revolute", "base", "a") +
                           urdfJoint("jb", "revolute", "base", "b") +
                           urdfJoint("again", "revolute", "a", "b")),
                 ErrorCategory::Model, {"link 'b'", "two parents", "'jb'", "'again'"});
}

TEST(UrdfInvalid, SelfLoop) {
  expectRejected(
      urdfRobot(urdfFrame("base") + urdfLink("a") + urdfJoint("ja", "revolute", "base", "a") +
                urdfJoint("loop", "revolute", "a", "a")),
      ErrorCategory::Model, {"joint 'loop'", "itself"});
}

TEST(UrdfInvalid, TwoRoots) {
  expectRejected(urdfRobot(urdfFrame("base") + urdfFrame("stray") + urdfLink("a") +
                           urdfJoint("ja", "revolute", "base", "a")),
                 ErrorCategory::Model, {"'base'", "'stray'", "root"});
}

TEST(UrdfInvalid, CycleBesideTheTree) {
  expectRejected(
      urdfRobot(urdfFrame("base") + urdfLink("a") + urdfLink("b") + urdfLink("c") +
                urdfJoint("ja", "revolute", "base", "a") + urdfJoint("jb", "revolute", "c", "b") +
                urdfJoint("jc", "revolute", "b", "c")),
      ErrorCategory::Model, {"cycle"});
}

TEST(UrdfInvalid, CycleWithoutRoot) {
  expectRejected(urdfRobot(urdfLink("a") + urdfLink("b") + urdfJoint("ab", "revolute", "a", "b") +
                           urdfJoint("ba", "revolute", "b", "a")),
                 ErrorCategory::Model, {"cycle"});
}

TEST(UrdfInvalid, JointToUndefinedLink) {
  expectRejected(urdfRobot(urdfFrame("base") + urdfJoint("j1", "revolute", "base", "ghost")),
                 ErrorCategory::Model, {"joint 'j1'", "'ghost'"});
}

TEST(UrdfInvalid, DuplicateLink) {
  expectRejected(urdfRobot(urdfFrame("base") + urdfLink("a") + urdfLink("a") +
                           urdfJoint("j1", "revolute", "base", "a")),
                 ErrorCategory::Model, {"link 'a'", "twice"});
}

TEST(UrdfInvalid, DuplicateJoint) {
  expectRejected(
      urdfRobot(urdfFrame("base") + urdfLink("a") + urdfLink("b") +
                urdfJoint("j", "revolute", "base", "a") + urdfJoint("j", "revolute", "a", "b")),
      ErrorCategory::Model, {"joint 'j'", "twice"});
}

// --- options ---------------------------------------------------------------------------------

TEST(UrdfInvalid, UnknownActiveJoint) {
  LoadOptions options;
  options.activeJoints = {"j1", "elbow"};
  expectRejected(twoLinkArm(), ErrorCategory::Input, {"'elbow'"}, options);
}

TEST(UrdfInvalid, UnknownLockedJoint) {
  LoadOptions options;
  options.locked["wrist"] = 0.0;
  expectRejected(twoLinkArm(), ErrorCategory::Input, {"'wrist'"}, options);
}

TEST(UrdfInvalid, UnknownActuatorJoint) {
  LoadOptions options;
  options.actuators["hip"] = {};
  expectRejected(twoLinkArm(), ErrorCategory::Input, {"'hip'"}, options);
}

TEST(UrdfInvalid, FixedJointGivenAsActive) {
  LoadOptions options;
  options.activeJoints = {"f"};
  expectRejected(
      urdfRobot(urdfFrame("base") + urdfLink("a") + urdfLink("b") +
                urdfJoint("j1", "revolute", "base", "a") + urdfJoint("f", "fixed", "a", "b")),
      ErrorCategory::Input, {"joint 'f'", "fixed"}, options);
}

TEST(UrdfInvalid, JointBothActiveAndLocked) {
  LoadOptions options;
  options.activeJoints = {"j1"};
  options.locked["j1"] = 0.0;
  expectRejected(twoLinkArm(), ErrorCategory::Input, {"joint 'j1'"}, options);
}

TEST(UrdfInvalid, ActiveJointListedTwice) {
  LoadOptions options;
  options.activeJoints = {"j1", "j2", "j1"};
  expectRejected(twoLinkArm(), ErrorCategory::Input, {"joint 'j1'", "twice"}, options);
}

TEST(UrdfInvalid, LockedValueNotFinite) {
  LoadOptions options;
  options.locked["j2"] = std::numeric_limits<double>::infinity();
  expectRejected(twoLinkArm(), ErrorCategory::Input, {"joint 'j2'"}, options);
}

TEST(UrdfInvalid, LockedOutsideLimits) {
  LoadOptions options;
  options.locked["j2"] = 1.5;
  expectRejected(twoLinkArm(), ErrorCategory::Input, {"joint 'j2'", "1.5"}, options);
}

TEST(UrdfInvalid, EverythingLocked) {
  LoadOptions options;
  options.locked = {{"j1", 0.0}, {"j2", 0.0}};
  expectRejected(twoLinkArm(), ErrorCategory::Input, {"locked"}, options);
}

TEST(UrdfInvalid, NonFiniteGravity) {
  LoadOptions options;
  options.gravity = Eigen::Vector3d(0, 0, std::numeric_limits<double>::quiet_NaN());
  expectRejected(twoLinkArm(), ErrorCategory::Input, {"gravity"}, options);
}

}  // namespace
