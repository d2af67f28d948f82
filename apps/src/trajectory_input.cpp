#include "trajectory_input.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <tuple>

#include "pemo/core/atomic_file.hpp"
#include "pemo/core/error.hpp"

namespace pemo::app {
namespace {

constexpr std::size_t kMaxTrajectoryBytes = 256u << 20;

// Columns of one kind (q, qd or qdd) as file column indices, in joint order.
using ColumnMap = std::map<std::string, std::size_t>;

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(0, 1);
    cells.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

void checkTimes(const GivenTrajectory& g, const std::vector<std::string>& where) {
  for (std::size_t j = 0; j < g.joints.size(); ++j)
    if (std::find(g.joints.begin() + static_cast<std::ptrdiff_t>(j) + 1, g.joints.end(),
                  g.joints[j]) != g.joints.end())
      throw InputError(g.file + ": joint '" + g.joints[j] + "' is named twice");
  if (g.t.size() < 2)
    throw InputError(g.file + ": needs at least 2 points, has " + std::to_string(g.t.size()));
  for (Eigen::Index k = 1; k < g.t.size(); ++k)
    if (!(g.t[k] > g.t[k - 1]))
      throw InputError(g.file + ":" + where[static_cast<std::size_t>(k)] + ": time " +
                       std::to_string(g.t[k]) + " s is not after the previous " +
                       std::to_string(g.t[k - 1]) + " s (times must increase)");
}

// A kind of derivative is given for every joint or for none.
Eigen::MatrixXd columnsOf(const ColumnMap& kind, const char* prefix, const GivenTrajectory& g,
                          const std::vector<std::vector<double>>& rows) {
  if (kind.empty()) return {};
  Eigen::MatrixXd x(static_cast<Eigen::Index>(g.joints.size()),
                    static_cast<Eigen::Index>(rows.size()));
  for (std::size_t j = 0; j < g.joints.size(); ++j) {
    const auto it = kind.find(g.joints[j]);
    if (it == kind.end())
      throw InputError(g.file + ": missing column " + prefix + g.joints[j] +
                       " (the other joints have one)");
    for (std::size_t r = 0; r < rows.size(); ++r)
      x(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(r)) = rows[r][it->second];
  }
  for (const auto& [joint, column] : kind)
    if (std::find(g.joints.begin(), g.joints.end(), joint) == g.joints.end())
      throw InputError(g.file + ": column " + prefix + joint + " has no position column q." +
                       joint);
  return x;
}

GivenTrajectory readCsv(const std::string& path, const std::string& text) {
  GivenTrajectory g;
  g.file = path;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty file, expected a header row");
  const auto header = splitCells(line);
  std::size_t timeColumn = header.size();
  ColumnMap positions, velocities, accelerations;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string& name = header[c];
    const auto has = [&](const char* prefix) { return name.rfind(prefix, 0) == 0; };
    if (name == "t")
      timeColumn = c;
    else if (has("q."))
      positions[name.substr(2)] = c, g.joints.push_back(name.substr(2));
    else if (has("qd."))
      velocities[name.substr(3)] = c;
    else if (has("qdd."))
      accelerations[name.substr(4)] = c;
    else if (has("tau.") || has("wrench.") || has("jerk.") || has("link."))
      continue;  // what pemo's own CSV adds
    else if (name.empty())
      throw InputError(path + ":1: column " + std::to_string(c + 1) + " has no name");
    else
      positions[name] = c, g.joints.push_back(name);
  }
  if (timeColumn == header.size()) throw InputError(path + ":1: missing column t");
  if (g.joints.empty()) throw InputError(path + ":1: no joint columns (q.<joint> or <joint>)");
  if (positions.size() != g.joints.size())
    throw InputError(path + ":1: a joint has two position columns");

  std::vector<std::vector<double>> rows;
  std::vector<std::string> lines;
  std::vector<double> times;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty() || line == "\r") continue;
    const auto cells = splitCells(line);
    const std::string where = std::to_string(number);
    if (cells.size() != header.size())
      throw InputError(path + ":" + where + ": " + std::to_string(cells.size()) +
                       " cells, the header has " + std::to_string(header.size()));
    std::vector<double> row(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      char* end = nullptr;
      row[c] = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end != '\0' || !std::isfinite(row[c]))
        throw InputError(path + ":" + where + ": column " + header[c] + ": '" + cells[c] +
                         "' is not a finite number");
    }
    times.push_back(row[timeColumn]);
    rows.push_back(std::move(row));
    lines.push_back(where);
  }
  g.t = Eigen::Map<Eigen::VectorXd>(times.data(), static_cast<Eigen::Index>(times.size()));
  g.q = columnsOf(positions, "q.", g, rows);
  g.qd = columnsOf(velocities, "qd.", g, rows);
  g.qdd = columnsOf(accelerations, "qdd.", g, rows);
  checkTimes(g, lines);
  return g;
}

std::string lineOf(const YAML::Node& node) {
  return std::to_string(node.Mark().line + 1);
}

[[noreturn]] void fail(const std::string& path, const YAML::Node& node, const std::string& what) {
  throw InputError(path + ":" + lineOf(node) + ": " + what);
}

double finite(const std::string& path, const YAML::Node& node, const std::string& item) {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value))
    fail(path, node, item + ": expected a finite number");
  return value;
}

// One of positions, velocities, accelerations of point k; an empty list means "not given".
bool readVector(const std::string& path, const YAML::Node& point, const char* key,
                const std::string& item, Eigen::Ref<Eigen::VectorXd> out) {
  const YAML::Node v = point[key];
  if (!v || (v.IsSequence() && v.size() == 0)) return false;
  if (!v.IsSequence() || static_cast<Eigen::Index>(v.size()) != out.size())
    fail(path, v,
         item + "." + key + ": expected a list of " + std::to_string(out.size()) +
             " numbers (one per joint name)");
  for (std::size_t j = 0; j < v.size(); ++j)
    out[static_cast<Eigen::Index>(j)] =
        finite(path, v[j], item + "." + key + "[" + std::to_string(j) + "]");
  return true;
}

GivenTrajectory readYaml(const std::string& path, const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  // MoveIt's RobotTrajectory wraps the message in `joint_trajectory:`.
  if (root.IsMap() && root["joint_trajectory"]) root = root["joint_trajectory"];
  if (!root.IsMap() || !root["joint_names"] || !root["points"])
    throw InputError(path + ": expected a JointTrajectory with joint_names and points");
  GivenTrajectory g;
  g.file = path;
  const YAML::Node names = root["joint_names"];
  if (!names.IsSequence() || names.size() == 0)
    fail(path, names, "joint_names: expected a list of names");
  for (const auto& name : names) {
    if (!name.IsScalar() || name.Scalar().empty()) fail(path, name, "joint_names: expected names");
    g.joints.push_back(name.Scalar());
  }
  const YAML::Node points = root["points"];
  if (!points.IsSequence()) fail(path, points, "points: expected a list");
  const auto J = static_cast<Eigen::Index>(g.joints.size());
  const auto N = static_cast<Eigen::Index>(points.size());
  g.t.resize(N);
  g.q.resize(J, N);
  Eigen::MatrixXd qd(J, N), qdd(J, N);
  int withVelocity = 0, withAcceleration = 0;
  std::vector<std::string> lines;
  for (Eigen::Index k = 0; k < N; ++k) {
    const YAML::Node p = points[static_cast<std::size_t>(k)];
    const std::string item = "points[" + std::to_string(k) + "]";
    if (!p.IsMap()) fail(path, p, item + ": expected a mapping");
    if (!readVector(path, p, "positions", item, g.q.col(k)))
      fail(path, p, item + ": missing positions");
    withVelocity += readVector(path, p, "velocities", item, qd.col(k));
    withAcceleration += readVector(path, p, "accelerations", item, qdd.col(k));
    const YAML::Node time = p["time_from_start"];
    if (!time || !time.IsMap() || !time["sec"] || !time["nanosec"])
      fail(path, p, item + ".time_from_start: expected {sec, nanosec}");
    g.t[k] = finite(path, time["sec"], item + ".time_from_start.sec") +
             1e-9 * finite(path, time["nanosec"], item + ".time_from_start.nanosec");
    lines.push_back(lineOf(p));
  }
  for (auto [count, what, x, into] :
       {std::make_tuple(withVelocity, "velocities", &qd, &g.qd),
        std::make_tuple(withAcceleration, "accelerations", &qdd, &g.qdd)}) {
    if (count != 0 && count != N)
      throw InputError(path + ": " + what + " are given at " + std::to_string(count) + " of " +
                       std::to_string(N) + " points (give them at all or none)");
    if (count == N) *into = *x;
  }
  checkTimes(g, lines);
  return g;
}

}  // namespace

GivenTrajectory readTrajectoryFile(const std::string& path) {
  const std::string text = readTextFile(path, kMaxTrajectoryBytes);
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".yaml" || ext == ".yml" ? readYaml(path, text) : readCsv(path, text);
}

}  // namespace pemo::app
