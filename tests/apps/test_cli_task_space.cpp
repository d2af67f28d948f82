// `pemo solve` on the task-space examples, checked from the written trajectory.csv with Orocos
// KDL (an independent forward kinematics, its chain built from urdfdom's parse): ur5's goal pose
// at t_f, its via point, the tool tip above the table and the link columns; panda's start pose and
// joint via point.

#include <gtest/gtest.h>

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;

KDL::Frame toKdl(const urdf::Pose& p) {
  return KDL::Frame(
      KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
      KDL::Vector(p.position.x, p.position.y, p.position.z));
}

// The chain from the root to `tip`, and the name of each of its movable joints in order.
KDL::Chain chainTo(const urdf::ModelInterface& model, const std::string& tip,
                   std::vector<std::string>& joints) {
  std::vector<urdf::JointConstSharedPtr> path;
  for (auto link = model.getLink(tip); link && link->parent_joint; link = link->getParent())
    path.insert(path.begin(), link->parent_joint);
  KDL::Chain chain;
  for (const auto& j : path) {
    const KDL::Frame origin = toKdl(j->parent_to_joint_origin_transform);
    KDL::Joint joint(j->name, KDL::Joint::None);
    if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS) {
      joint = KDL::Joint(j->name, origin.p, origin.M * KDL::Vector(j->axis.x, j->axis.y, j->axis.z),
                         KDL::Joint::RotAxis);
      joints.push_back(j->name);
    }
    chain.addSegment(KDL::Segment(j->child_link_name, joint, origin));
  }
  return chain;
}

// A trajectory.csv: its column indices by name and its rows of numbers.
struct CsvFile {
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<double>> rows;
};

CsvFile readCsvFile(const fs::path& path) {
  CsvFile csv;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  std::size_t c = 0;
  for (std::string name; std::getline(header, name, ',');) csv.column[name] = c++;
  while (std::getline(in, line)) {
    std::vector<double> x;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) x.push_back(std::stod(cell));
    csv.rows.push_back(x);
  }
  return csv;
}

// KDL's pose of the chain's tip at the joint values of one CSV row (NaN when KDL fails).
Eigen::Isometry3d kdlPose(KDL::ChainFkSolverPos_recursive& fk,
                          const std::vector<std::string>& joints, const CsvFile& csv,
                          const std::vector<double>& row) {
  KDL::JntArray q(static_cast<unsigned>(joints.size()));
  for (std::size_t j = 0; j < joints.size(); ++j)
    q(static_cast<unsigned>(j)) = row[csv.column.at("q." + joints[j])];
  KDL::Frame f;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (fk.JntToCart(q, f) < 0) pose.matrix().setConstant(std::nan(""));
  for (int a = 0; a < 3; ++a) {
    pose.translation()[a] = f.p[a];
    for (int b = 0; b < 3; ++b) pose.linear()(a, b) = f.M(a, b);
  }
  return pose;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(CliTaskSpace, Ur5PoseExampleMeetsItsTargetsByKdl) {
  const fs::path dir =
      fs::temp_directory_path() / ("pemo_cli_task_space_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string problem =
      (fs::path(PEMO_SOURCE_DIR) / "examples" / "robots" / "ur5_pose.yaml").string();
  const auto r =
      pemo::test::runPemo({"-q", "solve", problem, "--solver", "ipopt", "--out", dir.string()});
  ASSERT_EQ(r.exitStatus, 0) << r.err;

  const auto urdf =
      urdf::parseURDFFile(std::string(PEMO_SOURCE_DIR) + "/tests/data/robots/ur5_robot.urdf");
  ASSERT_TRUE(urdf);
  std::vector<std::string> joints;
  const KDL::Chain chain = chainTo(*urdf, "tool0", joints);
  ASSERT_EQ(joints.size(), 6u);
  KDL::ChainFkSolverPos_recursive fk(chain);

  const CsvFile csv = readCsvFile(dir / "trajectory.csv");
  const auto& column = csv.column;
  for (const char* axis : {"x", "y", "z"})
    ASSERT_EQ(column.count(std::string("link.tool0.") + axis), 1u);
  const Eigen::Vector3d goal(0.15, 0.83, 0.41), via(0.5, 0.52, 0.55);
  const Eigen::Quaterniond goalRotation =
      Eigen::Quaterniond(-0.0816, 0.8528, -0.3493, -0.3795).normalized();
  double lowestTip = 1e300, viaError = 1e300, columnError = 0.0;
  Eigen::Isometry3d last = Eigen::Isometry3d::Identity();
  int rows = 0;
  for (const auto& x : csv.rows) {
    const Eigen::Isometry3d pose = kdlPose(fk, joints, csv, x);
    const Eigen::Vector3d written(x[column.at("link.tool0.x")], x[column.at("link.tool0.y")],
                                  x[column.at("link.tool0.z")]);
    columnError = std::max(columnError, (written - pose.translation()).norm());
    lowestTip = std::min(lowestTip, (pose * Eigen::Vector3d(0, 0, 0.05)).z());
    if (std::abs(x[0] - 1.0) < 1e-12) viaError = (pose.translation() - via).norm();
    last = pose;
    ++rows;
  }
  EXPECT_GT(rows, 900);
  EXPECT_LT(columnError, 1e-9) << "the link columns are the tool0 origin";
  EXPECT_LT((last.translation() - goal).norm(), 1e-6);
  EXPECT_LT(Eigen::AngleAxisd(goalRotation.toRotationMatrix().transpose() * last.linear()).angle(),
            1e-6);
  EXPECT_LT(viaError, 1e-6);
  EXPECT_GE(lowestTip, 0.35 - 1e-6);
  EXPECT_TRUE(fs::exists(dir / "figures" / "link_tool0.svg"));
  fs::remove_all(dir);
}

// The panda example starts at a hand pose (its joint start is pemo's inverse kinematics) and
// passes a posture given for three joints half way: both checked from trajectory.csv with KDL,
// with the fingertips above the table throughout, and both drawn as marks in the figures.
TEST(CliTaskSpace, PandaPickExampleStartsAtItsHandPoseAndPassesItsPosture) {
  const fs::path dir =
      fs::temp_directory_path() / ("pemo_cli_panda_pick_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string problem =
      (fs::path(PEMO_SOURCE_DIR) / "examples" / "robots" / "panda_pick.yaml").string();
  const auto r =
      pemo::test::runPemo({"-q", "solve", problem, "--solver", "ipopt", "--out", dir.string()});
  ASSERT_EQ(r.exitStatus, 0) << r.err;

  const auto urdf =
      urdf::parseURDFFile(std::string(PEMO_SOURCE_DIR) + "/tests/data/robots/panda.urdf");
  ASSERT_TRUE(urdf);
  std::vector<std::string> joints;
  const KDL::Chain chain = chainTo(*urdf, "panda_hand", joints);
  ASSERT_EQ(joints.size(), 7u);
  KDL::ChainFkSolverPos_recursive fk(chain);
  const CsvFile csv = readCsvFile(dir / "trajectory.csv");
  ASSERT_GT(csv.rows.size(), 900u);
  ASSERT_EQ(csv.rows.size() % 2, 1u);  // the middle row is at t_f / 2
  const Eigen::Vector3d tip(0, 0, 0.1);

  const Eigen::Isometry3d first = kdlPose(fk, joints, csv, csv.rows.front());
  EXPECT_LT((first * tip - Eigen::Vector3d(0.5, -0.3, 0.05)).norm(), 1e-6);
  // rpy (π, 0, 0): the hand's z axis points down, its x axis along the root's.
  const Eigen::Matrix3d down = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).matrix();
  EXPECT_LT(Eigen::AngleAxisd(down.transpose() * first.linear()).angle(), 1e-6);

  const auto& middle = csv.rows[csv.rows.size() / 2];
  EXPECT_NEAR(middle[csv.column.at("t")], 0.5 * csv.rows.back()[csv.column.at("t")], 1e-12);
  const std::map<std::string, double> posture{
      {"panda_joint2", -0.2}, {"panda_joint4", -2.2}, {"panda_joint6", 2.0}};
  for (const auto& [joint, value] : posture)
    EXPECT_NEAR(middle[csv.column.at("q." + joint)], value, 1e-6) << joint;
  double lowest = 1e300;
  for (const auto& x : csv.rows) lowest = std::min(lowest, (kdlPose(fk, joints, csv, x) * tip).z());
  EXPECT_GE(lowest, 0.02 - 1e-6);

  const std::string path = readFile(dir / "figures" / "link_panda_hand.gp");
  EXPECT_NE(path.find("set label 'start' at 0.5,-0.29999999999999999,0.050000000000000003"),
            std::string::npos)
      << path;
  EXPECT_NE(path.find("$targets using 1:2:3 with points"), std::string::npos) << path;
  const std::string angles = readFile(dir / "figures" / "joint_angles.gp");
  for (const char* mark : {",-0.20000000000000001,2\n", ",-2.2000000000000002,4\n", ",2,6\n"})
    EXPECT_NE(angles.find(mark), std::string::npos) << mark << " in\n" << angles;
  for (const char* svg : {"link_panda_hand.svg", "joint_angles.svg"})
    EXPECT_TRUE(fs::exists(dir / "figures" / svg)) << svg;
  EXPECT_NE(readFile(dir / "figures" / "joint_angles.svg").find("via points"), std::string::npos);
  fs::remove_all(dir);
}

// summary.json of via points at free times: each one's solved normalized time and its seconds,
// its guess, and its error there; a given time stays as given.
TEST(CliTaskSpace, FreeViaTimesAreReportedSolvedInSummary) {
  const fs::path dir =
      fs::temp_directory_path() / ("pemo_cli_free_via_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string problem =
      (fs::path(PEMO_SOURCE_DIR) / "tests" / "tasks" / "ur5_free_via_problem.yaml").string();
  const auto r =
      pemo::test::runPemo({"-q", "solve", problem, "--solver", "ipopt", "--out", dir.string()});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  std::ifstream in(dir / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  const auto& vias = summary.at("via_points");
  ASSERT_EQ(vias.size(), 3u);
  const double tf = summary.at("final_time").get<double>();
  for (const auto& via : vias)
    EXPECT_NEAR(via.at("time_s").get<double>(), via.at("time").get<double>() * tf, 1e-12);
  const auto& pose = vias[0];
  EXPECT_TRUE(pose.at("free_time").get<bool>());
  EXPECT_NEAR(pose.at("initial_time").get<double>(), 0.7 / 3, 1e-15);
  EXPECT_GT(std::abs(pose.at("time").get<double>() - 0.7 / 3), 0.1) << "solved, not the guess";
  EXPECT_LE(pose.at("position_error").get<double>(), std::sqrt(3.0) * 0.001 + 1e-6);
  EXPECT_LE(vias[1].at("joint_error").get<double>(), 0.01 + 1e-6);
  EXPECT_FALSE(vias[2].at("free_time").get<bool>());
  EXPECT_EQ(vias[2].at("time").get<double>(), 0.7);
  EXPECT_EQ(vias[2].count("initial_time"), 0u);
  fs::remove_all(dir);
}

// With a jerk limit trajectory.csv holds the third derivative of every joint, which is the
// derivative of its own acceleration columns, within the limit; `pemo verify` reads the file
// with these and the link columns.
TEST(CliTaskSpace, JerkLimitWritesJerkColumnsThatVerifyReads) {
  const fs::path dir =
      fs::temp_directory_path() / ("pemo_cli_jerk_csv_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path arm = fs::path(PEMO_SOURCE_DIR) / "examples" / "humanoid_arm";
  const auto r =
      pemo::test::runPemo({"-q", "solve", (arm / "joint_load.yaml").string(), "--solver", "ipopt",
                           "--set", "limits.elbow.jerk=5", "--out", dir.string()});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  const CsvFile csv = readCsvFile(dir / "trajectory.csv");
  const auto& column = csv.column;
  const auto& rows = csv.rows;
  const std::vector<std::string> joints{"shoulder_flexion", "shoulder_abduction", "elbow"};
  for (const auto& j : joints) ASSERT_EQ(column.count("jerk." + j), 1u) << j;
  ASSERT_GT(rows.size(), 900u);
  // q̈ rises over each grid step by the integral of the jerk, which is piecewise linear (degree
  // 4): the trapezoid rule is exact but on steps with a knot, where it is off by at most
  // h² |Δ snap| / 8 <= h max |Δ jerk| / 4 over the steps.
  double worstRise = 0.0, bound = 0.0, elbow = 0.0;
  for (const auto& j : joints) {
    const std::size_t a = column.at("qdd." + j), d = column.at("jerk." + j);
    for (std::size_t m = 0; m + 1 < rows.size(); ++m) {
      const double h = rows[m + 1][0] - rows[m][0];
      const double rise = rows[m + 1][a] - rows[m][a];
      worstRise = std::max(worstRise, std::abs(rise - h * (rows[m][d] + rows[m + 1][d]) / 2));
      bound = std::max(bound, h * std::abs(rows[m + 1][d] - rows[m][d]) / 4);
    }
    if (j == "elbow")
      for (const auto& row : rows) elbow = std::max(elbow, std::abs(row[d]));
  }
  EXPECT_LE(worstRise, bound + 1e-12);
  EXPECT_LT(bound, 1e-3) << "a smooth jerk";
  EXPECT_LE(elbow, 5.0 * (1.0 + 1e-6));
  EXPECT_GT(elbow, 5.0 * (1.0 - 1e-3)) << "the limit binds";
  const auto v = pemo::test::runPemo(
      {"-q", "verify", (arm / "humanoid_arm.urdf").string(), (dir / "trajectory.csv").string()});
  EXPECT_EQ(v.exitStatus, 0) << v.out << v.err;
  fs::remove_all(dir);
}

// |jerk| <= 0.5 rad/s^3 cannot move the elbow by pi/4 in 2 s: both backends end infeasible,
// exit 1, with the results written and the status saying why.
TEST(CliTaskSpace, JerkLimitThatTheFixedFinalTimeCannotMeetExitsOne) {
  const std::string problem =
      (fs::path(PEMO_SOURCE_DIR) / "examples" / "humanoid_arm" / "joint_load.yaml").string();
  for (const std::string backend : {"ipopt", "slsqp"}) {
    const fs::path dir =
        fs::temp_directory_path() / ("pemo_cli_jerk_" + backend + std::to_string(::getpid()));
    fs::remove_all(dir);
    const auto r = pemo::test::runPemo({"-q", "solve", problem, "--solver", backend, "--set",
                                        "limits.elbow.jerk=0.5", "--out", dir.string()});
    EXPECT_EQ(r.exitStatus, 1) << backend << ": " << r.err;
    std::ifstream in(dir / "summary.json");
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find("\"status\": \"infeasible\""), std::string::npos) << backend;
    fs::remove_all(dir);
  }
}

}  // namespace
