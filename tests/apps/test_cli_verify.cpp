// `pemo export` and `pemo verify` end to end: the examples' solutions exported and certified
// again from the exported file alone, a motion built to break a torque limit between its
// points, a task whose limits hold only at the samples, and the invalid-input contract.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pemo/core/atomic_file.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/dynamics.hpp"
#include "pemo/multibody/urdf.hpp"
#include "pemo/tasks/verification.hpp"
#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using pemo::test::lineCount;
using pemo::test::runPemo;

const fs::path kArm = fs::path(PEMO_SOURCE_DIR) / "examples" / "humanoid_arm";
const std::string kUrdf = (kArm / "humanoid_arm.urdf").string();

class CliVerify : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir = fs::temp_directory_path() / ("pemo_cli_verify_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  static void TearDownTestSuite() { fs::remove_all(dir); }

  static std::string write(const std::string& name, const std::string& text) {
    const auto path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
  }

  // `pemo verify --json` on a file that should be valid input: exit expectedStatus, or either
  // 0 or 1 when expectedStatus < 0.
  static json verifyJson(const std::vector<std::string>& args, int expectedStatus) {
    std::vector<std::string> all{"verify", "--json"};
    all.insert(all.end(), args.begin(), args.end());
    const auto r = runPemo(all);
    if (expectedStatus >= 0)
      EXPECT_EQ(r.exitStatus, expectedStatus) << r.out << r.err;
    else
      EXPECT_TRUE(r.exitStatus == 0 || r.exitStatus == 1) << r.out << r.err;
    try {
      return json::parse(r.out);
    } catch (const json::exception&) {
      ADD_FAILURE() << "not JSON: " << r.out << r.err;
      return json::object();
    }
  }

  // Shoulder flexion from -pi/4 to pi/4, at rest at both points (the others held at 0), reaching
  // the second point at time_from_start {end}.
  static std::string restToRest(const std::string& name, const std::string& end) {
    return write(name,
                 "joint_names: [shoulder_flexion, shoulder_abduction, elbow]\npoints:\n"
                 "  - positions: [-0.7853981633974483, 0, 0]\n"
                 "    velocities: [0, 0, 0]\n    accelerations: [0, 0, 0]\n"
                 "    time_from_start: {sec: 0, nanosec: 0}\n"
                 "  - positions: [0.7853981633974483, 0, 0]\n"
                 "    velocities: [0, 0, 0]\n    accelerations: [0, 0, 0]\n"
                 "    time_from_start: {" +
                     end + "}\n");
  }

  void expectInvalid(const std::vector<std::string>& args, const std::string& mentioned) {
    const auto r = runPemo(args);
    EXPECT_EQ(r.exitStatus, 2) << r.out << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(mentioned), std::string::npos) << r.err;
  }

  static inline fs::path dir;
};

// Worst normalized violation per kind of a pemo CSV (t, q, qd, qdd, tau columns), computed here.
std::map<std::string, double> worstOfCsv(const std::string& path, const json& limits) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::map<std::string, double> worst = {
      {"position", -1e300}, {"velocity", -1e300}, {"torque", -1e300}};
  const auto lo = limits["position_min"], hi = limits["position_max"];
  const std::size_t J = lo.size();
  while (std::getline(in, line)) {
    std::vector<double> x;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) x.push_back(std::stod(cell));
    for (std::size_t j = 0; j < J; ++j) {
      const double q = x[1 + j], qd = x[1 + J + j], tau = x[1 + 3 * J + j];
      const double l = lo[j].get<double>(), u = hi[j].get<double>();
      worst["position"] = std::max(worst["position"], std::max(q - u, l - q) / (u - l));
      worst["velocity"] =
          std::max(worst["velocity"], std::abs(qd) / limits["velocity"][j].get<double>() - 1.0);
      worst["torque"] =
          std::max(worst["torque"], std::abs(tau) / limits["torque"][j].get<double>() - 1.0);
    }
  }
  return worst;
}

// Every example solved, exported at the default 1 kHz and verified from the file alone. The
// verdict must be the truth about the spline: pemo's own check (its grid and the maxima between
// its points) must hold, and agree with the spline's values at 20001 times, evaluated exactly
// from summary.json by `pemo export --format csv`; verify must say the same of the file.
TEST_F(CliVerify, ExportedJointTrajectoryOfEveryExampleIsJudgedAsItsSpline) {
  for (const char* name : {"time_optimal", "joint_load", "vertical_torque"}) {
    SCOPED_TRACE(name);
    const auto out = dir / name;
    const auto solved = runPemo({"solve", (kArm / (std::string(name) + ".yaml")).string(), "--out",
                                 out.string(), "--every", "0"});
    ASSERT_EQ(solved.exitStatus, 0) << solved.err;
    const json summary = json::parse(pemo::readTextFile((out / "summary.json").string()));
    const double tf = summary["final_time"].get<double>();
    const json& own = summary["max_violation"];

    const auto exported = runPemo({"export", out.string(), "--format", "joint-trajectory"});
    ASSERT_EQ(exported.exitStatus, 0) << exported.err;
    const auto yaml = (out / "joint_trajectory_1000hz.yaml").string();
    ASSERT_TRUE(fs::exists(yaml));
    const auto dense = (out / "dense.csv").string();
    const std::string denseRate = std::to_string(static_cast<int>(std::ceil(20000 / tf)));
    ASSERT_EQ(runPemo({"export", out.string(), "--format", "csv", "--rate", denseRate, "--out",
                       dense, "--uniform"})
                  .exitStatus,
              0);
    const auto truth = worstOfCsv(dense, summary["limits"]);
    const json v = verifyJson({kUrdf, yaml}, 0);
    EXPECT_TRUE(v.value("holds", false)) << v.dump(2);
    EXPECT_NE(v["interpolation"].get<std::string>().find("quintic"), std::string::npos);
    for (const char* kind : {"position", "velocity", "torque"}) {
      SCOPED_TRACE(kind);
      const double mine = own[kind]["value"].get<double>();
      const double theirs = v["max_violation"][kind]["value"].get<double>();
      EXPECT_LE(truth.at(kind), 1e-6);
      if (mine > -pemo::tasks::kPeakSearchMargin) {
        // Both searched this maximum, on the spline and on the quintics through the exported
        // points (which are the spline, the knots being points); no grid finds more.
        EXPECT_NEAR(theirs, mine, 1e-9);
        EXPECT_LE(truth.at(kind), mine + 1e-12);
      } else {
        // Grid values only: each grid's worst, within its spacing's accuracy.
        EXPECT_NEAR(theirs, truth.at(kind), 1e-3 * std::abs(truth.at(kind)));
      }
    }
    // 1 kHz up to half a millisecond before t_f, t_f, and the 15 interior knots of the spline
    // (20 control points, degree 4) where they are not on the 1 kHz grid.
    const auto points = v["points"].get<int>();
    const int regular = static_cast<int>(std::floor((tf - 5e-4) * 1000)) + 2;
    EXPECT_GE(points, regular);
    EXPECT_LE(points, regular + 15);
    // Times as time_from_start: the last point is t_f, rounded down to the nanosecond.
    const std::string text = pemo::readTextFile(yaml);
    const auto last = text.rfind("time_from_start: {sec: ");
    ASSERT_NE(last, std::string::npos);
    const double sec = std::stod(text.substr(last + 23));
    const double nanosec = std::stod(text.substr(text.find("nanosec: ", last) + 9));
    EXPECT_LE(sec + 1e-9 * nanosec, tf);
    EXPECT_GT(sec + 1e-9 * nanosec, tf - 1.01e-9);

    // The CSV form at another rate gets the same verdict.
    const auto csv = (out / "export.csv").string();
    ASSERT_EQ(runPemo({"export", out.string(), "--format", "csv", "--rate", "2000", "--out", csv})
                  .exitStatus,
              0);
    const json c = verifyJson({kUrdf, csv}, 0);
    EXPECT_TRUE(c.value("holds", false)) << c.dump(2);
  }
}

// The real robots' examples as shipped (with Ipopt, their backend; the 40 / 400 panda left out
// for time): each solved, exported at 1 kHz and verified from the file with the summary's locks,
// and verify's worst torque is pemo's own, both having searched between their grid points.
TEST_F(CliVerify, ExportedRobotExamplesHoldTheirLimits) {
  const fs::path robots = fs::path(PEMO_SOURCE_DIR) / "examples" / "robots";
  int checked = 0, problems = 0;
  for (const auto& entry : fs::directory_iterator(robots)) {
    const auto file = entry.path();
    problems += file.extension() == ".yaml";
    if (file.extension() != ".yaml" || file.stem() == "panda_joint_load_fine") continue;
    SCOPED_TRACE(file.stem().string());
    const auto out = dir / file.stem();
    const auto solved = runPemo({"solve", file.string(), "--out", out.string(), "--every", "0"});
    ASSERT_EQ(solved.exitStatus, 0) << solved.err;
    ASSERT_EQ(runPemo({"export", out.string()}).exitStatus, 0);
    const json summary = json::parse(pemo::readTextFile((out / "summary.json").string()));
    std::vector<std::string> args{summary["urdf"].get<std::string>(),
                                  (out / "joint_trajectory_1000hz.yaml").string()};
    std::string locks;
    for (const auto& [name, value] : summary["locked"].items())
      locks += (locks.empty() ? "" : ",") + name + "=" + std::to_string(value.get<double>());
    if (!locks.empty()) args.insert(args.end(), {"--lock", locks});
    const json v = verifyJson(args, 0);
    EXPECT_TRUE(v.value("holds", false)) << v.dump(2);
    const double mine = summary["max_violation"]["torque"]["value"].get<double>();
    if (mine > -pemo::tasks::kPeakSearchMargin) {
      EXPECT_NEAR(v["max_violation"]["torque"]["value"].get<double>(), mine, 1e-9);
    }
    ++checked;
  }
  EXPECT_GE(checked, 8);
  EXPECT_EQ(checked, problems - 1);
}

// A strict 1 kHz grid (`--uniform`) leaves the spline's knots between points, where a quintic
// through them differs from the spline: on time_optimal, whose torque limits are active, by more
// than the tolerance; adding the knots (the default) removes exactly that difference.
TEST_F(CliVerify, KnotsInTheExportMakeTheQuinticsTheSpline) {
  const auto out = dir / "time_optimal";
  ASSERT_EQ(runPemo({"solve", (kArm / "time_optimal.yaml").string(), "--out", out.string(),
                     "--every", "0"})
                .exitStatus,
            0);
  const json summary = json::parse(pemo::readTextFile((out / "summary.json").string()));
  const double mine = summary["max_violation"]["torque"]["value"].get<double>();
  const auto uniform = (out / "uniform.yaml").string();
  ASSERT_EQ(runPemo({"export", out.string(), "--uniform", "--out", uniform}).exitStatus, 0);
  const json strict = verifyJson({kUrdf, uniform}, -1);
  EXPECT_GT(strict["max_violation"]["torque"]["value"].get<double>(), mine + 1e-7);
  ASSERT_EQ(runPemo({"export", out.string()}).exitStatus, 0);
  const json knots = verifyJson({kUrdf, (out / "joint_trajectory_1000hz.yaml").string()}, 0);
  EXPECT_NEAR(knots["max_violation"]["torque"]["value"].get<double>(), mine, 1e-9);
}

// Shoulder flexion from -pi/4 to pi/4 in T seconds, at rest at both points, the others held:
// the quintic between the points accelerates hardest at t* = T (1/2 -+ sqrt(3)/6), |q''| =
// 10 sqrt(3)/3 * delta / T^2. Without gravity tau_0 = M_00 q'' exactly (M_00 does not depend on
// q_0), zero at both points: the limit is broken only between them.
TEST_F(CliVerify, FindsATorqueViolationBetweenThePoints) {
  const double T = 0.15, delta = M_PI / 2;
  const std::string yaml = restToRest("between.yaml", "sec: 0, nanosec: 150000000");
  const auto model = pemo::multibody::loadUrdf(kUrdf);
  pemo::multibody::Data data(model);
  pemo::multibody::computeMassMatrix(model, data, Eigen::Vector3d(0.0, 0.0, 0.0));
  const double peak = data.massMatrix(0, 0) * 10.0 * std::sqrt(3.0) / 3.0 * delta / (T * T);
  const double limit = model.joints[0].limits.effort;
  ASSERT_GT(peak, 1.05 * limit) << "the case must break the limit";

  const json v = verifyJson({kUrdf, yaml, "--gravity", "0,0,0"}, 1);
  const json& torque = v["max_violation"]["torque"];
  EXPECT_FALSE(torque["holds"].get<bool>());
  EXPECT_EQ(torque["joint"], "shoulder_flexion");
  EXPECT_NEAR(torque["value"].get<double>(), peak / limit - 1.0, 1e-4);
  const double early = T * (0.5 - std::sqrt(3.0) / 6.0);
  const double t = torque["time"].get<double>();
  EXPECT_LT(std::min(std::abs(t - early), std::abs(t - (T - early))), 2e-3 * T) << t;
  EXPECT_TRUE(v["max_violation"]["position"]["holds"].get<bool>());

  // The text form names the kind, the time and the joint on one line.
  const auto r = runPemo({"verify", kUrdf, yaml, "--gravity", "0,0,0"});
  EXPECT_EQ(r.exitStatus, 1);
  EXPECT_NE(r.out.find("torque       VIOLATED"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("joint shoulder_flexion"), std::string::npos) << r.out;
}

// The paper's time-optimal task with its limits imposed only at 20 samples (no convex hulls,
// no refinement): pemo's own dense check refuses it, and so does verify on its export, at a
// time between the samples.
TEST_F(CliVerify, SeesViolationsBetweenSamplesOfASampledOnlySolve) {
  const auto out = dir / "sampled";
  const auto solved =
      runPemo({"solve", (kArm / "time_optimal.yaml").string(), "--out", out.string(), "--every",
               "0", "--set", "trajectory.samples=20", "--set", "constraints.position_hull=false",
               "--set", "constraints.velocity_hull=false", "--set", "constraints.position=true",
               "--set", "constraints.velocity=true", "--set", "verify.refine=false"});
  ASSERT_EQ(solved.exitStatus, 1) << solved.err;
  const json summary = json::parse(pemo::readTextFile((out / "summary.json").string()));
  const double tf = summary["final_time"].get<double>();
  ASSERT_EQ(runPemo({"export", out.string()}).exitStatus, 0);
  const json v = verifyJson({kUrdf, (out / "joint_trajectory_1000hz.yaml").string()}, 1);
  EXPECT_FALSE(v["holds"].get<bool>());
  // The worst violation, of the same kind and joint as pemo's own dense check found, lies
  // between two of the 20 samples.
  std::string kind;
  double worst = 0.0;
  for (const char* k : {"position", "velocity", "torque"})
    if (v["max_violation"][k]["value"].get<double>() > worst) {
      worst = v["max_violation"][k]["value"].get<double>();
      kind = k;
    }
  ASSERT_FALSE(kind.empty());
  EXPECT_GT(worst, 1e-4);
  const json& mine = v["max_violation"][kind];
  const json& pemos = summary["max_violation"][kind];
  EXPECT_EQ(mine["joint"], pemos["joint"]);
  EXPECT_NEAR(mine["time"].get<double>(), pemos["time"].get<double>(), 0.01 * tf);
  EXPECT_NEAR(mine["value"].get<double>(), pemos["value"].get<double>(),
              0.05 * pemos["value"].get<double>());
  const double step = tf / 19;
  const double t = mine["time"].get<double>();
  EXPECT_GT(std::abs(t / step - std::round(t / step)), 0.02) << t << " is at a sample";
}

// Shoulder flexion by pi/2 in 1 s as one quintic at rest at both ends: peak |q''| =
// 10 sqrt(3)/3 * pi/2 = 9.07 rad/s^2, and |q'''| = 60 * pi/2 = 94.2 rad/s^3 at both ends.
TEST_F(CliVerify, LimitsFileAddsJerkAndAccelerationLimits) {
  const std::string yaml = restToRest("slow.yaml", "sec: 1, nanosec: 0");
  EXPECT_TRUE(verifyJson({kUrdf, yaml}, 0)["max_violation"]["jerk"].is_null());
  const auto tight = write("tight.yaml",
                           "limits:\n  shoulder_flexion: {jerk: 90, acceleration: 9.1}\n"
                           "  elbow: {jerk: 1}\n");
  const json v = verifyJson({kUrdf, yaml, "--limits", tight}, 1);
  const json& jerk = v["max_violation"]["jerk"];
  EXPECT_FALSE(jerk["holds"].get<bool>());
  EXPECT_EQ(jerk["joint"], "shoulder_flexion");
  EXPECT_NEAR(jerk["value"].get<double>(), 60 * M_PI / 2 / 90 - 1, 1e-9);
  EXPECT_TRUE(v["max_violation"]["acceleration"]["holds"].get<bool>());
  EXPECT_NEAR(v["max_violation"]["acceleration"]["value"].get<double>(),
              10 * std::sqrt(3.0) / 3 * M_PI / 2 / 9.1 - 1, 1e-5);
  // A lower effort limit in the file replaces the URDF's.
  const auto weak = write("weak.yaml", "limits:\n  shoulder_flexion: {effort: 1}\n");
  const json w = verifyJson({kUrdf, yaml, "--limits", weak}, 1);
  EXPECT_EQ(w["max_violation"]["torque"]["joint"], "shoulder_flexion");
  expectInvalid(
      {"verify", kUrdf, yaml, "--limits", write("bad.yaml", "limits:\n  elbow: {snap: 1}\n")},
      "snap");
  expectInvalid(
      {"verify", kUrdf, yaml, "--limits", write("knee.yaml", "limits:\n  knee: {jerk: 1}\n")},
      "knee");
}

TEST_F(CliVerify, BadInputExitsTwoWithOneLine) {
  const std::string header = "t,q.shoulder_flexion,q.shoulder_abduction,q.elbow\n";
  expectInvalid({"verify", kUrdf,
                 write("no_t.csv", "q.shoulder_flexion,q.shoulder_abduction,q.elbow\n0,0,0\n")},
                "missing column t");
  // Without --active the file's joints move and the others are held; with it, all must be there.
  const auto noElbow =
      write("no_elbow.csv", "t,q.shoulder_flexion,q.shoulder_abduction\n0,0,0\n1,0,0\n");
  EXPECT_EQ(runPemo({"verify", kUrdf, noElbow}).exitStatus, 0);
  expectInvalid({"verify", kUrdf, noElbow, "--active", "shoulder_flexion,shoulder_abduction,elbow"},
                "elbow");
  expectInvalid({"verify", kUrdf, write("back.csv", header + "0,0,0,0\n0.5,0,0,0\n0.4,0,0,0\n")},
                "back.csv:4");
  expectInvalid({"verify", kUrdf, write("nan.csv", header + "0,0,0,0\n0.5,nan,0,0\n")},
                "nan.csv:3");
  expectInvalid(
      {"verify", kUrdf,
       write("knee.csv",
             "t,q.knee,q.shoulder_flexion,q.shoulder_abduction,q.elbow\n0,0,0,0,0\n1,0,0,0,0\n")},
      "knee");
  expectInvalid({"verify", kUrdf,
                 write("half.csv",
                       header.substr(0, header.size() - 1) + ",qd.elbow\n0,0,0,0,0\n1,0,0,0,0\n")},
                "qd.shoulder_flexion");
  expectInvalid({"verify", kUrdf,
                 write("short.yaml",
                       "joint_names: [shoulder_flexion, shoulder_abduction, elbow]\n"
                       "points:\n  - positions: [0, 0]\n"
                       "    time_from_start: {sec: 0, nanosec: 0}\n")},
                "short.yaml:3: points[0].positions");
  expectInvalid({"verify", kUrdf,
                 write("one.yaml",
                       "joint_names: [shoulder_flexion, shoulder_abduction, elbow]\n"
                       "points:\n  - positions: [0, 0, 0]\n"
                       "    time_from_start: {sec: 0, nanosec: 0}\n")},
                "at least 2 points");
  expectInvalid({"verify", kUrdf, (dir / "missing.csv").string()}, "missing.csv");
  expectInvalid({"export", (dir / "nowhere").string()}, "summary.json");
}

}  // namespace
