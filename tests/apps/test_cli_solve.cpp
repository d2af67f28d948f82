// `pemo solve` end to end: each shipped problem with each backend through the built binary,
// then every written file checked against physics and the contract, independently of pemo's
// own writers (own CSV reader, own de Boor evaluation, dynamics recomputed from the URDF).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "pemo/core/atomic_file.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/dynamics.hpp"
#include "pemo/multibody/kernel_path.hpp"
#include "pemo/multibody/urdf.hpp"
#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using pemo::test::runPemo;

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t c = 0; c < header.size(); ++c)
      if (header[c] == name) return c;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Csv readCsv(const fs::path& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line;
  const auto cells = [](const std::string& text) {
    std::vector<std::string> out;
    std::stringstream s(text);
    std::string cell;
    while (std::getline(s, cell, ',')) out.push_back(cell);
    return out;
  };
  std::getline(in, line);
  csv.header = cells(line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const auto& cell : cells(line)) row.push_back(std::strtod(cell.c_str(), nullptr));
    csv.rows.push_back(row);
  }
  return csv;
}

double limitValue(const json& v) {
  return v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>();
}

// The textbook de Boor recursion (The NURBS Book A3.1 in its triangular form), written here so
// the check does not use pemo's basis code.
double deBoor(const std::vector<double>& knots, const std::vector<double>& c, int p, double u) {
  const int n = static_cast<int>(c.size());
  int k = p;
  while (k < n - 1 && u >= knots[static_cast<std::size_t>(k + 1)]) ++k;
  std::vector<double> d(static_cast<std::size_t>(p + 1));
  for (int j = 0; j <= p; ++j)
    d[static_cast<std::size_t>(j)] = c[static_cast<std::size_t>(j + k - p)];
  for (int r = 1; r <= p; ++r)
    for (int j = p; j >= r; --j) {
      const double left = knots[static_cast<std::size_t>(j + k - p)];
      const double right = knots[static_cast<std::size_t>(j + 1 + k - r)];
      const double a = right > left ? (u - left) / (right - left) : 0.0;
      d[static_cast<std::size_t>(j)] =
          (1.0 - a) * d[static_cast<std::size_t>(j - 1)] + a * d[static_cast<std::size_t>(j)];
    }
  return d[static_cast<std::size_t>(p)];
}

struct Case {
  std::string problem, backend;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.problem << " with " << c.backend;
}

class CliSolve : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("pemo_cli_solve_" + GetParam().problem + "_" +
                                       GetParam().backend + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir);  // kept for a look when something failed
  }
  fs::path dir;
};

TEST_P(CliSolve, WritesAVerifiedSolutionThatMatchesTheDynamics) {
  const auto problem =
      fs::path(PEMO_SOURCE_DIR) / "examples" / "humanoid_arm" / (GetParam().problem + ".yaml");
  const auto out = dir / "result";
  const auto r = runPemo({"solve", problem.string(), "--solver", GetParam().backend, "--out",
                          out.string(), "--every", "5"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_EQ(r.err.find("error:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("iter "), std::string::npos) << "no progress lines:\n" << r.err;
  EXPECT_NE(r.err.find("worst normalized violation"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("optimality: stationarity"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(", certified"), std::string::npos) << r.err;

  // summary.json: every key of the contract.
  const json s = json::parse(pemo::readTextFile((out / "summary.json").string()));
  for (const char* key :
       {"problem",    "solver",      "status",         "success", "objective", "final_time",
        "iterations", "evaluations", "solve_time_s",   "joints",  "limits",    "max_violation",
        "cost",       "urdf",        "locked",         "gravity", "actuators", "start",
        "goal",       "degree",      "control_points", "samples", "spline"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s["problem"], GetParam().problem);
  EXPECT_EQ(s["solver"], GetParam().backend);
  EXPECT_EQ(s["kernel_path"], pemo::multibody::toString(pemo::multibody::defaultKernelPath()));
  EXPECT_TRUE(s["success"].get<bool>());
  // The certificate, with its tolerances, as measured numbers.
  const json& o = s["optimality"];
  EXPECT_TRUE(o["certified"].get<bool>()) << o.dump();
  EXPECT_LE(o["stationarity"].get<double>(), o["tolerances"]["stationarity"].get<double>());
  EXPECT_LE(o["complementarity"].get<double>(), o["tolerances"]["complementarity"].get<double>());
  EXPECT_EQ(o["multipliers"], GetParam().backend == "ipopt" ? "backend" : "least_squares")
      << o.dump();
  EXPECT_EQ(s["cost"]["name"], GetParam().problem);  // the shipped plugins are named so
  EXPECT_TRUE(fs::path(s["urdf"].get<std::string>()).is_absolute());
  for (const char* kind : {"position", "velocity", "torque"}) {
    EXPECT_TRUE(s["max_violation"][kind].contains("value")) << kind;
    EXPECT_TRUE(s["max_violation"][kind].contains("time")) << kind;
    EXPECT_TRUE(s["max_violation"][kind].contains("joint")) << kind;
    EXPECT_LE(s["max_violation"][kind]["value"].get<double>(), 1e-6) << kind;
  }
  const auto joints = s["joints"].get<std::vector<std::string>>();
  const std::size_t nj = joints.size();
  ASSERT_EQ(nj, 3u);
  for (const char* key : {"position_min", "position_max", "velocity", "torque"})
    ASSERT_EQ(s["limits"][key].size(), nj) << key;

  // trajectory.csv: columns in the documented order.
  const Csv csv = readCsv(out / "trajectory.csv");
  std::vector<std::string> expected{"t"};
  for (const char* prefix : {"q.", "qd.", "qdd.", "tau."})
    for (const auto& j : joints) expected.push_back(prefix + j);
  for (const auto& j : joints)
    for (const char* c : {"fx", "fy", "fz", "mx", "my", "mz"})
      expected.push_back("wrench." + j + "." + c);
  ASSERT_EQ(csv.header, expected);

  // A uniform grid of at least 10x the constraint samples, from 0 to t_f.
  const double tf = s["final_time"].get<double>();
  const std::size_t m = csv.rows.size();
  ASSERT_GE(m, 10 * (s["samples"].get<std::size_t>() - 1) + 1);
  EXPECT_EQ(csv.rows.front()[0], 0.0);
  EXPECT_NEAR(csv.rows.back()[0], tf, 1e-12 * tf);
  for (std::size_t k = 0; k < m; ++k) {
    ASSERT_EQ(csv.rows[k].size(), expected.size()) << "row " << k;
    EXPECT_NEAR(csv.rows[k][0], tf * static_cast<double>(k) / static_cast<double>(m - 1),
                1e-12 * tf);
  }

  // Boundary conditions (8)-(11).
  for (std::size_t j = 0; j < nj; ++j) {
    EXPECT_NEAR(csv.rows.front()[1 + j], s["start"][j].get<double>(), 1e-9) << joints[j];
    EXPECT_NEAR(csv.rows.back()[1 + j], s["goal"][j].get<double>(), 1e-9) << joints[j];
    EXPECT_NEAR(csv.rows.front()[1 + nj + j], 0.0, 1e-9) << joints[j];
    EXPECT_NEAR(csv.rows.back()[1 + nj + j], 0.0, 1e-9) << joints[j];
  }

  // Every limit on every row, normalized as the summary reports it.
  for (std::size_t k = 0; k < m; ++k)
    for (std::size_t j = 0; j < nj; ++j) {
      const double lo = limitValue(s["limits"]["position_min"][j]);
      const double hi = limitValue(s["limits"]["position_max"][j]);
      const double q = csv.rows[k][1 + j];
      if (std::isfinite(hi - lo)) {
        EXPECT_LE((q - hi) / (hi - lo), 1e-6) << joints[j] << " at row " << k;
        EXPECT_LE((lo - q) / (hi - lo), 1e-6) << joints[j] << " at row " << k;
      }
      EXPECT_LE(std::abs(csv.rows[k][1 + nj + j]) / limitValue(s["limits"]["velocity"][j]) - 1.0,
                1e-6)
          << joints[j] << " at row " << k;
      EXPECT_LE(std::abs(csv.rows[k][1 + 3 * nj + j]) / limitValue(s["limits"]["torque"][j]) - 1.0,
                1e-6)
          << joints[j] << " at row " << k;
    }

  // Torques and wrenches equal the dynamics recomputed from q, q̇, q̈ of the same row, with the
  // model rebuilt from what the summary records (not from the problem file).
  pemo::multibody::LoadOptions options;
  for (const auto& [name, value] : s["locked"].items()) options.locked[name] = value.get<double>();
  options.gravity = Eigen::Vector3d(s["gravity"][0].get<double>(), s["gravity"][1].get<double>(),
                                    s["gravity"][2].get<double>());
  for (const auto& [name, a] : s["actuators"].items())
    options.actuators[name] = {a["rotor_inertia"].get<double>(), a["gear_ratio"].get<double>()};
  options.activeJoints = joints;
  const auto model = pemo::multibody::loadUrdf(s["urdf"].get<std::string>(), options);
  ASSERT_EQ(model.jointNames(), joints);
  pemo::multibody::Data data(model);
  Eigen::VectorXd q(nj), qd(nj), qdd(nj);
  for (std::size_t k = 0; k < m; ++k) {
    const auto& row = csv.rows[k];
    for (std::size_t j = 0; j < nj; ++j) {
      q(static_cast<Eigen::Index>(j)) = row[1 + j];
      qd(static_cast<Eigen::Index>(j)) = row[1 + nj + j];
      qdd(static_cast<Eigen::Index>(j)) = row[1 + 2 * nj + j];
    }
    pemo::multibody::computeInverseDynamics(model, data, q, qd, qdd);
    for (std::size_t j = 0; j < nj; ++j) {
      const double tau = data.tau(static_cast<Eigen::Index>(j));
      EXPECT_NEAR(row[1 + 3 * nj + j], tau, 1e-9 * std::max(1.0, std::abs(tau)))
          << joints[j] << " at row " << k;
      for (int c = 0; c < 6; ++c) {
        const double w = data.wrench[j](c);
        EXPECT_NEAR(row[1 + 4 * nj + 6 * j + static_cast<std::size_t>(c)], w,
                    1e-9 * std::max(1.0, std::abs(w)))
            << joints[j] << " wrench " << c << " at row " << k;
      }
    }
    if (HasFailure()) break;  // one bad row says enough
  }

  // The spline in summary.json reproduces q(t) of the CSV: q = Σ c_j N_j(t / t_f).
  const auto knots = s["spline"]["knots"].get<std::vector<double>>();
  const int degree = s["degree"].get<int>();
  EXPECT_EQ(knots.front(), 0.0);
  EXPECT_EQ(knots.back(), 1.0);
  for (std::size_t j = 0; j < nj; ++j) {
    const auto c = s["spline"]["coefficients"][joints[j]].get<std::vector<double>>();
    ASSERT_EQ(c.size(), s["control_points"].get<std::size_t>());
    ASSERT_EQ(knots.size(), c.size() + static_cast<std::size_t>(degree) + 1);
    for (std::size_t k = 0; k < m; ++k)
      ASSERT_NEAR(deBoor(knots, c, degree, csv.rows[k][0] / tf), csv.rows[k][1 + j], 1e-9)
          << joints[j] << " at row " << k;
  }

  // Figures, each with its script next to it.
  for (const char* stem : {"torque_normalized", "velocity_normalized", "wrench_forces",
                           "wrench_moments", "joint_angles"}) {
    EXPECT_TRUE(fs::exists(out / "figures" / (std::string(stem) + ".gp"))) << stem;
    if (std::system("gnuplot --version >/dev/null 2>&1") == 0) {
      EXPECT_TRUE(fs::exists(out / "figures" / (std::string(stem) + ".svg"))) << stem;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(PaperProblems, CliSolve,
                         ::testing::Values(Case{"time_optimal", "slsqp"},
                                           Case{"time_optimal", "ipopt"},
                                           Case{"joint_load", "slsqp"}, Case{"joint_load", "ipopt"},
                                           Case{"vertical_torque", "slsqp"},
                                           Case{"vertical_torque", "ipopt"}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.problem + "_" + info.param.backend;
                         });

// A backend told to stop on a 10 % change of f leaves time_optimal far from its optimum, with
// no torque limit active: feasible, not optimal, exit 1, and the line and summary say which
// condition failed and by how much.
TEST(CliSolveOptimality, AnEarlyStopIsNotOptimalAndExitsOne) {
  const fs::path dir =
      fs::temp_directory_path() / ("pemo_cli_not_optimal_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const auto problem =
      fs::path(PEMO_SOURCE_DIR) / "examples" / "humanoid_arm" / "time_optimal.yaml";
  const auto r =
      runPemo({"solve", problem.string(), "--solver", "slsqp", "--out", (dir / "out").string(),
               "--set", "solver.options.tolerance=0.1", "--set", "solver.options.restarts=0"});
  EXPECT_EQ(r.exitStatus, 1) << r.err;
  EXPECT_NE(r.err.find("not_optimal (NOT a solution)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not certify as optimal: stationarity"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("NOT certified"), std::string::npos) << r.err;
  const json s = json::parse(pemo::readTextFile((dir / "out" / "summary.json").string()));
  EXPECT_EQ(s["status"], "not_optimal");
  EXPECT_FALSE(s["success"].get<bool>());
  EXPECT_LE(s["max_violation"]["worst"].get<double>(), 1e-6) << "the early stop is feasible";
  EXPECT_FALSE(s["optimality"]["certified"].get<bool>());
  EXPECT_GT(s["optimality"]["stationarity"].get<double>(), 1e-3);
  EXPECT_TRUE(s["continuations"].empty());
  if (!HasFailure()) fs::remove_all(dir);
}

// The kernel path pemo ran on is in summary.json, and on joint_load (a smooth problem with one
// optimum here) both paths reach the same solution; on the non-convex vertical_torque they
// need not (docs/benchmarks.md).
TEST(CliSolveKernelPaths, BothPathsReachTheSameJointLoadOptimum) {
  if (!pemo::multibody::kernelPathAvailable(pemo::multibody::KernelPath::Avx2)) {
    GTEST_SKIP() << "this build or CPU has only the portable kernel path";
  }
  const fs::path dir =
      fs::temp_directory_path() / ("pemo_cli_kernel_paths_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const auto problem = fs::path(PEMO_SOURCE_DIR) / "examples" / "humanoid_arm" / "joint_load.yaml";
  const char* old = std::getenv("PEMO_KERNEL");
  const std::string saved = old ? old : "";
  json summary[2];
  const char* paths[2] = {"portable", "avx2"};
  for (int i = 0; i < 2; ++i) {
    setenv("PEMO_KERNEL", paths[i], 1);
    const auto out = dir / paths[i];
    const auto r = runPemo({"-q", "solve", problem.string(), "--out", out.string()});
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    summary[i] = json::parse(pemo::readTextFile((out / "summary.json").string()));
    EXPECT_EQ(summary[i]["kernel_path"], paths[i]);
  }
  if (old) {
    setenv("PEMO_KERNEL", saved.c_str(), 1);
  } else {
    unsetenv("PEMO_KERNEL");
  }
  const double a = summary[0]["objective"].get<double>(), b = summary[1]["objective"].get<double>();
  EXPECT_NEAR(a, b, 1e-7 * std::abs(a));
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
