// Output writers of the pemo command line on synthetic data: trajectory.csv, figures, the
// statistics of `pemo bench`, the paper's claims and report.

#include <gtest/gtest.h>

#include <chrono>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <set>
#include <sstream>

#include "bench_stats.hpp"
#include "figures.hpp"
#include "paper_claims.hpp"
#include "pemo/core/atomic_file.hpp"
#include "pemo/core/error.hpp"
#include "report.hpp"
#include "solution_metrics.hpp"
#include "trajectory_csv.hpp"

namespace {

namespace fs = std::filesystem;
using namespace pemo::app;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> parts;
  std::stringstream s(line);
  std::string part;
  while (std::getline(s, part, separator)) parts.push_back(part);
  return parts;
}

// Samples of `nj` joints on `m` uniform times in [0, tf] whose entries are distinct awkward
// doubles, so a lost digit or a swapped column shows.
pemo::tasks::SolutionSamples awkwardSamples(int nj, int m, double tf) {
  pemo::tasks::SolutionSamples s;
  s.t = Eigen::VectorXd::LinSpaced(m, 0.0, tf);
  s.q.resize(nj, m);
  s.qd.resize(nj, m);
  s.qdd.resize(nj, m);
  s.tau.resize(nj, m);
  s.wrench.assign(static_cast<std::size_t>(nj), Eigen::Matrix<double, 6, Eigen::Dynamic>(6, m));
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < nj; ++j) {
      const double base = (k + 1) * 10.0 + j;
      s.q(j, k) = base / 3.0;
      s.qd(j, k) = -base / 7.0;
      s.qdd(j, k) = base * 1e-300;
      s.tau(j, k) = base * 1.234567890123456789e17;
      for (int c = 0; c < 6; ++c) s.wrench[static_cast<std::size_t>(j)](c, k) = base + c / 11.0;
    }
  return s;
}

pemo::tasks::LimitSet limits3() {
  pemo::tasks::LimitSet l;
  l.lower = Eigen::Vector3d(-M_PI / 2, 0.0, 0.0);
  l.upper = Eigen::Vector3d(M_PI, M_PI, 3 * M_PI / 4);
  l.velocity = Eigen::Vector3d(12.6, 6.3, 12.6);
  l.effort = Eigen::Vector3d(415.0, 480.0, 165.0);
  return l;
}

TEST(TrajectoryCsv, ColumnsFollowTheDesignOrder) {
  const std::vector<std::string> expected = {
      "t",           "q.a",         "q.b",         "qd.a",        "qd.b",        "qdd.a",
      "qdd.b",       "tau.a",       "tau.b",       "wrench.a.fx", "wrench.a.fy", "wrench.a.fz",
      "wrench.a.mx", "wrench.a.my", "wrench.a.mz", "wrench.b.fx", "wrench.b.fy", "wrench.b.fz",
      "wrench.b.mx", "wrench.b.my", "wrench.b.mz"};
  EXPECT_EQ(trajectoryColumns({"a", "b"}), expected);
}

TEST(TrajectoryCsv, JerkColumnsFollowTheWrenchesBeforeTheLinks) {
  auto samples = awkwardSamples(2, 3, 0.5);
  samples.jerk = Eigen::MatrixXd(2, 3);
  samples.jerk << 1.0 / 3.0, -2e5, 7e-9, 4.0, 5.5, -6.25;
  const std::vector<LinkPath> links{{"hand", Eigen::Matrix3Xd::Constant(3, 3, 0.125)}};
  const auto columns = trajectoryColumns({"a", "b"}, links, true);
  ASSERT_EQ(columns.size(), 21u + 2u + 3u);
  EXPECT_EQ(columns[21], "jerk.a");
  EXPECT_EQ(columns[22], "jerk.b");
  EXPECT_EQ(columns[23], "link.hand.x");
  std::stringstream in(trajectoryCsv(samples, {"a", "b"}, links, true));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(split(line, ','), columns);
  for (int row = 0; std::getline(in, line); ++row) {
    const auto cells = split(line, ',');
    ASSERT_EQ(cells.size(), columns.size());
    for (int j = 0; j < 2; ++j)
      EXPECT_EQ(std::strtod(cells[static_cast<std::size_t>(21 + j)].c_str(), nullptr),
                samples.jerk(j, row));
  }
  samples.jerk.resize(0, 0);
  EXPECT_THROW(trajectoryCsv(samples, {"a", "b"}, links, true), pemo::Error)
      << "asked for jerk columns without the samples' jerk";
}

TEST(TrajectoryCsv, ReadsBackToTheSameDoubles) {
  const auto samples = awkwardSamples(2, 7, 0.83);
  const auto text = trajectoryCsv(samples, {"a", "b"});
  std::stringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(split(line, ','), trajectoryColumns({"a", "b"}));
  int row = 0;
  while (std::getline(in, line)) {
    const auto cells = split(line, ',');
    ASSERT_EQ(cells.size(), 21u) << line;
    std::vector<double> v;
    for (const auto& cell : cells) v.push_back(std::strtod(cell.c_str(), nullptr));
    EXPECT_EQ(v[0], samples.t(row));
    for (int j = 0; j < 2; ++j) {
      EXPECT_EQ(v[1 + j], samples.q(j, row));
      EXPECT_EQ(v[3 + j], samples.qd(j, row));
      EXPECT_EQ(v[5 + j], samples.qdd(j, row));
      EXPECT_EQ(v[7 + j], samples.tau(j, row));
      for (int c = 0; c < 6; ++c)
        EXPECT_EQ(v[static_cast<std::size_t>(9 + 6 * j + c)],
                  samples.wrench[static_cast<std::size_t>(j)](c, row));
    }
    ++row;
  }
  EXPECT_EQ(row, 7);
}

// A shape mismatch is pemo's bug, not the user's input: an internal error (exit 3).
TEST(TrajectoryCsv, RejectsSamplesThatDoNotMatchTheJoints) {
  const auto samples = awkwardSamples(2, 5, 1.0);
  auto internal = [](const pemo::Error& e) {
    return e.category() == pemo::ErrorCategory::Internal;
  };
  try {
    trajectoryCsv(samples, {"a", "b", "c"});
    ADD_FAILURE() << "no error";
  } catch (const pemo::Error& e) {
    EXPECT_TRUE(internal(e)) << e.what();
  }
  auto broken = samples;
  broken.wrench[1].resize(6, 4);
  try {
    trajectoryCsv(broken, {"a", "b"});
    ADD_FAILURE() << "no error";
  } catch (const pemo::Error& e) {
    EXPECT_TRUE(internal(e)) << e.what();
  }
}

TEST(BenchStats, SpreadUsesInterpolatedQuartiles) {
  const auto odd = spreadOf({3.0, 1.0, 2.0});
  EXPECT_DOUBLE_EQ(odd.median, 2.0);
  EXPECT_DOUBLE_EQ(odd.min, 1.0);
  EXPECT_DOUBLE_EQ(odd.max, 3.0);
  const auto even = spreadOf({4.0, 1.0, 3.0, 2.0});
  EXPECT_DOUBLE_EQ(even.median, 2.5);
  EXPECT_DOUBLE_EQ(even.q1, 1.75);  // 1 + 0.75 * (2 - 1)
  EXPECT_DOUBLE_EQ(even.q3, 3.25);
  EXPECT_TRUE(std::isnan(spreadOf({}).median));
}

TEST(BenchStats, PerformanceProfileFollowsDolanMore) {
  const auto p =
      performanceProfile({"a", "b"}, {{1.0, 2.0}, {4.0, 2.0}, {3.0, kInf}, {kInf, kInf}});
  EXPECT_EQ(p.ratios[0], (std::vector<double>{1.0, 2.0, 1.0, kInf}));
  EXPECT_EQ(p.ratios[1], (std::vector<double>{2.0, 1.0, kInf, kInf}));
  EXPECT_DOUBLE_EQ(p.fraction(0, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(p.fraction(1, 1.0), 0.25);
  EXPECT_DOUBLE_EQ(p.fraction(1, 1.99), 0.25);
  EXPECT_DOUBLE_EQ(p.fraction(1, 2.0), 0.5);
  EXPECT_DOUBLE_EQ(p.fraction(0, 1e9), 0.75);  // a failure never counts
  EXPECT_EQ(p.breakpoints(), (std::vector<double>{1.0, 2.0}));
  EXPECT_THROW(performanceProfile({"a", "b"}, {{1.0}}), pemo::InputError);

  const auto csv = split(performanceProfileCsv(p), '\n');
  ASSERT_EQ(csv.size(), 4u);  // header, tau = 1, 2 and one step beyond
  EXPECT_EQ(csv[0], "tau,a,b");
  EXPECT_EQ(csv[1], "1,0.5,0.25");
  EXPECT_EQ(csv[2], "2,0.75,0.5");
}

// Samples of the paper's arm with planted peaks: torque of joint 0 at its limit, joint 2 at
// 99.5 %, joint 1 at half; q_0 decreasing first; joint 1 coming within 0.5 % of q_max.
pemo::tasks::SolutionSamples plantedSamples() {
  auto s = awkwardSamples(3, 101, 2.0);
  const auto l = limits3();
  for (int k = 0; k < 101; ++k) {
    const double t = s.t(k);
    s.q(0, k) = -M_PI / 4 - 0.3 * std::sin(M_PI * t);  // first moves negative
    s.q(1, k) = 0.5 + (M_PI - 0.5 - 0.005 * M_PI) * std::sin(M_PI * t / 2.0);
    s.q(2, k) = 0.3;
    for (int j = 0; j < 3; ++j) {
      s.qd(j, k) = 0.5 * l.velocity(j) * std::sin(M_PI * t);
      s.tau(j, k) = 0.1 * l.effort(j);
    }
    for (int c = 0; c < 6; ++c) s.wrench[0](c, k) = 0.0;
    s.wrench[0].col(k).head<3>() << 3.0, 4.0, 0.0;      // |f| = 5
    s.wrench[0].col(k).tail<3>() << 0.0, 0.0, 2.0 + t;  // |m| peaks at 4
  }
  s.tau(0, 40) = -415.0;
  s.tau(1, 50) = 240.0;
  s.tau(2, 60) = 0.995 * 165.0;
  return s;
}

TEST(SolutionMetrics, FindsPlantedPeaksAndDirection) {
  const auto m = solutionMetrics(plantedSamples(), {"j0", "j1", "j2"}, limits3());
  EXPECT_DOUBLE_EQ(m.peakTorque(0), 1.0);
  EXPECT_DOUBLE_EQ(m.peakTorque(1), 0.5);
  EXPECT_NEAR(m.peakTorque(2), 0.995, 1e-12);
  EXPECT_NEAR(m.peakVelocity(1), 0.5, 1e-12);
  EXPECT_EQ(m.activeTorqueCount(), 2);
  EXPECT_NEAR(m.positionReach(1), 0.995, 1e-9);
  EXPECT_DOUBLE_EQ(m.peakForce, 5.0);
  EXPECT_DOUBLE_EQ(m.peakMoment, 4.0);
  EXPECT_EQ(m.initialDirection, -1);
  EXPECT_EQ(m.activeLimits(), "torque: j0, j2; position: j1");
  EXPECT_DOUBLE_EQ(m.peakMotor(), 1.0);
}

TEST(SolutionMetrics, StartAndGoalOnABoundDoNotCountAsActive) {
  auto s = plantedSamples();
  s.q.row(1).setZero();                          // joint 1 sits on q_min = 0 all the time...
  for (int k = 2; k < 99; ++k) s.q(1, k) = 1.0;  // ...but only at the ends
  const auto m = solutionMetrics(s, {"j0", "j1", "j2"}, limits3());
  EXPECT_LT(m.positionReach(1), 0.99);
}

TEST(SolutionMetrics, RejectsMismatchedLimits) {
  auto l = limits3();
  l.effort.resize(2);
  EXPECT_THROW(solutionMetrics(plantedSamples(), {"j0", "j1", "j2"}, l), pemo::InputError);
}

std::vector<PaperRun> passingRuns(const std::string& backend) {
  const std::vector<std::string> joints{"j0", "j1", "j2"};
  auto make = [&](const char* task, Eigen::Vector3d torque, Eigen::Vector3d velocity, double force,
                  double moment, int direction) {
    PaperRun r;
    r.task = task;
    r.backend = backend;
    r.folder = std::string(task) + "_" + backend;
    r.status = "solved";
    r.success = true;
    r.metrics.joints = joints;
    r.metrics.peakTorque = torque;
    r.metrics.peakVelocity = velocity;
    r.metrics.positionReach = Eigen::Vector3d::Zero();
    r.metrics.peakForce = force;
    r.metrics.peakMoment = moment;
    r.metrics.initialDirection = direction;
    r.figures = {"torque_normalized.svg"};
    return r;
  };
  return {make(kTimeOptimal, {1.0, 0.7, 0.6}, {0.8, 0.4, 0.3}, 120.0, 60.0, 1),
          make(kJointLoad, {0.3, 0.2, 0.1}, {0.2, 0.1, 0.1}, 60.0, 20.0, 1),
          make(kVerticalTorque, {1.0, 0.995, 0.7}, {0.5, 0.5, 0.5}, 90.0, 100.0, -1)};
}

std::vector<bool> passes(const std::vector<ClaimVerdict>& verdicts) {
  std::vector<bool> out;
  for (const auto& v : verdicts) out.push_back(v.pass);
  return out;
}

TEST(PaperClaims, AllPassWhenThePaperIsReproduced) {
  const auto v = judgeClaims(passingRuns("slsqp"), {"slsqp"});
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(passes(v), (std::vector<bool>{true, true, true}))
      << v[0].evidence << v[1].evidence << v[2].evidence;
}

TEST(PaperClaims, EachClaimFailsOnItsOwnCounterexample) {
  auto runs = passingRuns("slsqp");
  runs[0].metrics.peakTorque << 0.98, 0.5, 0.5;  // time-optimal leaves every limit inactive
  EXPECT_EQ(passes(judgeClaims(runs, {"slsqp"})), (std::vector<bool>{false, true, true}));

  runs = passingRuns("slsqp");
  runs[1].metrics.peakMoment = 61.0;  // joint load does not lower the coupling moment
  EXPECT_EQ(passes(judgeClaims(runs, {"slsqp"})), (std::vector<bool>{true, false, true}));
  runs = passingRuns("slsqp");
  runs[1].metrics.peakVelocity(2) = 0.95;  // a motor limit nearly active
  EXPECT_EQ(passes(judgeClaims(runs, {"slsqp"})), (std::vector<bool>{true, false, true}));

  runs = passingRuns("slsqp");
  runs[2].metrics.initialDirection = 0;  // no clear swing-up
  EXPECT_EQ(passes(judgeClaims(runs, {"slsqp"})), (std::vector<bool>{true, true, false}));
  runs = passingRuns("slsqp");
  runs[2].metrics.peakTorque(1) = 0.9;  // only one torque limit reached
  EXPECT_EQ(passes(judgeClaims(runs, {"slsqp"})), (std::vector<bool>{true, true, false}));
}

TEST(PaperClaims, MissingOrFailedRunsFailTheirClaims) {
  auto runs = passingRuns("slsqp");
  runs[0].success = false;
  runs[0].status = "iteration_limit";
  const auto v = judgeClaims(runs, {"slsqp", "ipopt"});
  ASSERT_EQ(v.size(), 6u);
  // The joint-load claim compares against time-optimal, so it fails with it.
  EXPECT_EQ(passes(v), (std::vector<bool>{false, false, true, false, false, false}));
  EXPECT_NE(v[0].evidence.find("iteration_limit"), std::string::npos) << v[0].evidence;
  EXPECT_NE(v[3].evidence.find("not run"), std::string::npos) << v[3].evidence;
}

TEST(PaperClaims, BestRunsTakeTheLowestCertifiedObjectiveOverBackends) {
  auto runs = passingRuns("slsqp");
  auto ipopt = passingRuns("ipopt");
  runs[0].objective = 0.9;  // time-optimal: slsqp worse
  ipopt[0].objective = 0.8;
  runs[1].objective = 5.0;  // joint load: ipopt lower but not a solution
  ipopt[1].objective = 4.0;
  ipopt[1].success = false;
  runs[2].success = false;  // vertical torque: nobody solved it
  ipopt[2].success = false;
  runs.insert(runs.end(), ipopt.begin(), ipopt.end());
  const auto best = bestRuns(runs);
  ASSERT_EQ(best.size(), 3u);
  EXPECT_EQ(best[0].chosenFrom, "ipopt");
  EXPECT_EQ(best[0].backend, kBest);
  EXPECT_EQ(best[1].chosenFrom, "slsqp");
  EXPECT_DOUBLE_EQ(best[1].objective, 5.0);
  EXPECT_FALSE(best[2].success);
  const auto v = judgeClaims(best, {kBest});
  EXPECT_EQ(passes(v), (std::vector<bool>{true, true, false}));
}

PaperFindings findingsOf(std::vector<PaperRun> runs) {
  for (auto& run : runs) {
    run.starts = {{0, 0, 0.0, "solved", true, 1.0, 0.8, 10, 0.1},
                  {1, 1, 0.05, "iteration_limit", false, 2.0, 0.9, 3000, 1.0}};
    run.bestStart = 0;
  }
  PaperFindings f;
  f.runs = runs;
  f.best = bestRuns(runs);
  f.verdicts = judgeClaims(f.best, {kBest});
  f.backendVerdicts = judgeClaims(f.runs, {"ipopt"});
  f.starts = 2;
  f.perturbation = 0.05;
  return f;
}

TEST(PaperReport, HasTheTableEveryStartEveryVerdictAndTheFigureLinks) {
  auto runs = passingRuns("ipopt");
  runs[1].metrics.peakMoment = 61.0;  // the joint-load claim fails
  const auto report = paperReport(findingsOf(runs));
  for (const char* column :
       {"| task |", "backend", "status", "t_f [s]", "objective", "iterations", "solve time",
        "worst violation", "peak \\|f\\|", "peak \\|m\\|", "limits active", "start |"})
    EXPECT_NE(report.find(column), std::string::npos) << column;
  EXPECT_NE(report.find("**PASS** time-optimal"), std::string::npos) << report;
  EXPECT_NE(report.find("**FAIL** joint-load"), std::string::npos) << report;
  EXPECT_NE(report.find("  - ipopt: holds — "), std::string::npos) << report;
  EXPECT_NE(report.find("  - ipopt: does not hold — "), std::string::npos) << report;
  EXPECT_NE(report.find("| time_optimal | ipopt | 1 (best) | iteration_limit |"), std::string::npos)
      << report;
  EXPECT_NE(report.find("against the paper's 0.83 s"), std::string::npos) << report;
  EXPECT_NE(report.find("| task | backend | 0 | 1 |\n|---|---|---|---|\n"), std::string::npos)
      << report;
  EXPECT_NE(report.find("(joint_load_ipopt/figures/torque_normalized.svg)"), std::string::npos);
  EXPECT_NE(report.find("torque: j0"), std::string::npos);
}

std::set<std::string> referencedColumns(const std::string& script) {
  std::set<std::string> names;
  const std::regex pattern("column\\('([^']*)'\\)");
  for (std::sregex_iterator it(script.begin(), script.end(), pattern), end; it != end; ++it)
    names.insert((*it)[1]);
  return names;
}

TEST(Figures, ScriptsReadOnlyColumnsTheCsvHasAndDrawTheLimits) {
  auto limits = limits3();
  limits.effort(1) = kInf;  // no torque limit: left out of the normalized torque plot
  const std::vector<std::string> joints{"shoulder_flexion", "shoulder_abduction", "elbow"};
  const auto figures = solutionFigures(joints, limits, "shoulder_flexion");
  const auto columns = trajectoryColumns(joints);
  const std::set<std::string> available(columns.begin(), columns.end());
  std::set<std::string> stems;
  for (const auto& f : figures) {
    stems.insert(f.stem);
    for (const auto& name : referencedColumns(f.script))
      EXPECT_TRUE(available.count(name)) << f.stem << " reads missing column " << name;
    EXPECT_NE(f.script.find("'../trajectory.csv'"), std::string::npos) << f.stem;
    EXPECT_NE(f.script.find("set xlabel 't [s]'"), std::string::npos) << f.stem;
    EXPECT_NE(f.script.find("set ylabel"), std::string::npos) << f.stem;
  }
  EXPECT_EQ(stems, (std::set<std::string>{"torque_normalized", "velocity_normalized",
                                          "wrench_forces", "wrench_moments", "joint_angles"}));
  const auto& torque = figures[0].script;
  EXPECT_NE(torque.find("set arrow from graph 0, first 1 to graph 1, first 1 nohead"),
            std::string::npos)
      << torque;
  EXPECT_NE(torque.find("set arrow from graph 0, first -1 to graph 1, first -1 nohead"),
            std::string::npos);
  EXPECT_NE(torque.find("column('tau.elbow') / 165)"), std::string::npos) << torque;
  EXPECT_EQ(torque.find("tau.shoulder_abduction"), std::string::npos) << torque;
  const auto wrench = referencedColumns(figures[3].script);
  EXPECT_EQ(wrench,
            (std::set<std::string>{"t", "wrench.shoulder_flexion.mx", "wrench.shoulder_flexion.my",
                                   "wrench.shoulder_flexion.mz"}));
  EXPECT_NE(figures[4].script.find("first 2.3561944901923448 nohead dt 2 lt 3"), std::string::npos)
      << figures[4].script;  // 3π/4, the elbow's upper limit
}

// A link's path figure marks the positions the task sets for the plotted point only: a via
// position of another point on the same link is not on that path.
TEST(Figures, ALinkPathMarksTheTargetsOfItsOwnPoint) {
  pemo::tasks::TaskSpec spec;
  spec.hasGoalPose = true;
  spec.goalPose.link = "tool0";
  spec.goalPose.position = Eigen::Vector3d(0.25, 0.5, 0.75);
  pemo::tasks::ViaPoint onPath, offPath, joints;
  onPath.pose.link = offPath.pose.link = "tool0";
  onPath.pose.position = Eigen::Vector3d(1, 2, 3);
  offPath.pose.position = Eigen::Vector3d(4, 5, 6);
  offPath.pose.point = Eigen::Vector3d(0, 0, 0.05);
  joints.q = Eigen::VectorXd::Constant(2, 0.5);
  spec.viaPoints = {offPath, joints, onPath};
  const auto figures = taskSpaceFigures(spec, {"a", "b"}, {{"tool0", {}, {}}});
  ASSERT_EQ(figures.size(), 1u);
  const std::string& script = figures[0].script;
  EXPECT_NE(script.find("set label 'goal' at 0.25,0.5,0.75"), std::string::npos) << script;
  EXPECT_NE(script.find("set label 'via 3' at 1,2,3"), std::string::npos) << script;
  EXPECT_EQ(script.find("via 1"), std::string::npos) << script;
  EXPECT_EQ(script.find("start"), std::string::npos) << script;
  EXPECT_NE(script.find("$targets << EOD\n0.25,0.5,0.75\n1,2,3\nEOD\n"), std::string::npos)
      << script;
  const auto angles =
      solutionFigures({"a", "b", "c"}, limits3(), "a", "../trajectory.csv", 1, {{0.5, 1, 0.25}});
  EXPECT_NE(angles[4].script.find("$vias << EOD\n0.5,0.25,2\nEOD\n"), std::string::npos)
      << angles[4].script;
}

class FigureFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    root =
        fs::temp_directory_path() /
        ("pemo_test_figures_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root);
    fs::create_directories(root / "figures");
    const std::vector<std::string> joints{"a", "b", "c"};
    pemo::writeFileAtomically((root / "trajectory.csv").string(),
                              trajectoryCsv(plantedSamples(), joints));
    figures = solutionFigures(joints, limits3(), "a");
  }
  void TearDown() override {
    unsetenv("PEMO_GNUPLOT");
    fs::remove_all(root);
  }
  fs::path root;
  std::vector<FigureScript> figures;
};

TEST_F(FigureFolder, GnuplotDrawsEverySvgNextToItsScript) {
  ASSERT_EQ(std::system("gnuplot --version >/dev/null 2>&1"), 0)
      << "gnuplot is a dependency (Debian gnuplot-nox, scripts/debian-packages.txt)";
  std::ostringstream messages;
  pemo::Log log(pemo::Verbosity::Normal, messages);
  const auto run = renderFigures((root / "figures").string(), figures, log);
  EXPECT_EQ(run.made.size(), figures.size()) << messages.str();
  EXPECT_TRUE(run.missing.empty());
  EXPECT_EQ(run.reason, "");
  for (const auto& f : figures) {
    const auto svg = root / "figures" / (f.stem + ".svg");
    ASSERT_TRUE(fs::exists(svg)) << svg;
    EXPECT_TRUE(fs::exists(root / "figures" / (f.stem + ".gp")));
    const auto text = pemo::readTextFile(svg.string());
    EXPECT_NE(text.find("<svg"), std::string::npos);
    EXPECT_NE(text.find("t [s]"), std::string::npos) << f.stem << ": x label missing";
  }
  for (const auto& entry : fs::directory_iterator(root / "figures"))
    EXPECT_EQ(entry.path().extension() == ".tmp", false) << entry.path();
  EXPECT_EQ(messages.str(), "");
}

TEST_F(FigureFolder, MissingGnuplotWarnsAndKeepsTheScripts) {
  setenv("PEMO_GNUPLOT", "/nonexistent/gnuplot", 1);
  std::ostringstream messages;
  pemo::Log log(pemo::Verbosity::Normal, messages);
  const auto run = renderFigures((root / "figures").string(), figures, log);
  EXPECT_TRUE(run.made.empty());
  EXPECT_EQ(run.missing.size(), figures.size());
  for (const auto& f : figures) {
    EXPECT_TRUE(fs::exists(root / "figures" / (f.stem + ".gp"))) << f.stem;
    EXPECT_FALSE(fs::exists(root / "figures" / (f.stem + ".svg"))) << f.stem;
  }
  EXPECT_NE(messages.str().find("warning: "), std::string::npos) << messages.str();
  EXPECT_NE(messages.str().find("not found"), std::string::npos) << messages.str();
}

TEST_F(FigureFolder, FailingScriptIsAWarningNotAnError) {
  ASSERT_EQ(std::system("gnuplot --version >/dev/null 2>&1"), 0)
      << "gnuplot is a dependency (Debian gnuplot-nox, scripts/debian-packages.txt)";
  std::ostringstream messages;
  pemo::Log log(pemo::Verbosity::Normal, messages);
  const auto run =
      renderFigures((root / "figures").string(),
                    {figures[0], {"broken", "plot '../no_such.csv' using 1:2\n"}, figures[1]}, log);
  // One gnuplot draws them all: the broken script costs only its own figure.
  ASSERT_EQ(run.made.size(), 2u) << messages.str();
  EXPECT_EQ(run.missing, std::vector<std::string>{"broken"});
  EXPECT_TRUE(fs::exists(root / "figures" / "broken.gp"));
  EXPECT_FALSE(fs::exists(root / "figures" / "broken.svg"));
  EXPECT_NE(messages.str().find("failed"), std::string::npos) << messages.str();
  EXPECT_NE(messages.str().find("no_such.csv"), std::string::npos) << messages.str();
}

TEST_F(FigureFolder, AGnuplotThatCannotStartIsNotCalledMissing) {
  const auto notExecutable = root / "gnuplot";
  pemo::writeFileAtomically(notExecutable.string(), "not a program");
  setenv("PEMO_GNUPLOT", notExecutable.c_str(), 1);
  std::ostringstream messages;
  pemo::Log log(pemo::Verbosity::Normal, messages);
  const auto run = renderFigures((root / "figures").string(), figures, log);
  EXPECT_TRUE(run.made.empty());
  EXPECT_EQ(run.reason.find("not found"), std::string::npos) << run.reason;
  EXPECT_NE(run.reason.find("cannot start"), std::string::npos) << run.reason;
  EXPECT_NE(run.reason.find("exec: Permission denied"), std::string::npos) << run.reason;
}

TEST_F(FigureFolder, ASlowGnuplotIsKilledAtItsTimeLimit) {
  const auto slow = root / "slow_gnuplot.sh";
  pemo::writeFileAtomically(slow.string(), "#!/bin/sh\nexec sleep 30\n");
  fs::permissions(slow, fs::perms::owner_all);
  setenv("PEMO_GNUPLOT", slow.c_str(), 1);
  std::ostringstream messages;
  pemo::Log log(pemo::Verbosity::Normal, messages);
  RenderLimits limits;
  limits.timeoutSeconds = 0.3;
  const auto started = std::chrono::steady_clock::now();
  const auto run = renderFigures((root / "figures").string(), figures, log, limits);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_LT(elapsed, 5.0);
  EXPECT_GE(elapsed, 0.3);
  EXPECT_EQ(run.missing.size(), figures.size());
  EXPECT_NE(run.reason.find("did not finish within the 0.3 s"), std::string::npos) << run.reason;
}

TEST(Figures, LongCsvsAreDecimatedToAtMostTwoThousandPointsPerCurve) {
  EXPECT_EQ(figureDecimation(2000), 1);
  EXPECT_EQ(figureDecimation(2001), 2);
  EXPECT_EQ(figureDecimation(1000001), 501);
  const auto scripts = solutionFigures({"a", "b", "c"}, limits3(), "a", "../trajectory.csv", 7);
  for (const auto& s : scripts)
    EXPECT_NE(s.script.find("csv every 7 using"), std::string::npos) << s.stem;
}

}  // namespace
