#include "pemo/tasks/problem_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "joint_values_file.hpp"
#include "limits_section.hpp"
#include "pemo/core/atomic_file.hpp"
#include "pemo/core/error.hpp"
#include "pemo/core/utf8.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/dynamics.hpp"
#include "pemo/multibody/urdf.hpp"
#include "pemo/solvers/registry.hpp"
#include "task_space_file.hpp"
#include "yaml_view.hpp"

namespace fs = std::filesystem;

namespace pemo::tasks {
namespace {

using detail::checkInside;
using detail::jointVector;

constexpr int kMaxSamples = 100000;
constexpr int kMaxControlPoints = 1000;
constexpr double kMaxJacobianEntries = 2e7;  // ~ 320 MB of Jacobian values and structure
constexpr int kMaxStarts = 1000;             // resource cap: each start is a whole solve
constexpr double kMaxFinalTime = 1e4;        // [s]; beyond it t_f^2 scalings lose all precision

double finalTimeValue(const YamlView& v) {
  const double value = v.positive();
  if (value > kMaxFinalTime)
    v.fail("final time " + v.string() + " s is over the cap of " + std::to_string(kMaxFinalTime) +
           " s");
  return value;
}

std::map<std::string, double> jointMap(const YamlView& v) {
  std::map<std::string, double> out;
  v.expectMap();
  for (const auto& key : v.keys()) out[key] = v[key].number();
  return out;
}

Eigen::Vector3d vector3(const YamlView& v) {
  if (!v.isSequence() || v.size() != 3) v.fail("expected a list of 3 numbers");
  return {v.at(0).number(), v.at(1).number(), v.at(2).number()};
}

multibody::LoadOptions modelOptions(const YamlView& m) {
  m.expectMap({"urdf", "active", "locked", "gravity", "actuators"});
  multibody::LoadOptions load;
  load.requireLimits = true;
  load.lockSyntax = multibody::LockSyntax::ProblemFile;
  if (m.has("active")) {
    const auto a = m["active"];
    if (!a.isSequence()) a.fail("expected a list of joint names");
    for (std::size_t i = 0; i < a.size(); ++i) load.activeJoints.push_back(a.at(i).string());
  }
  if (m.has("locked")) load.locked = jointMap(m["locked"]);
  if (m.has("gravity")) load.gravity = vector3(m["gravity"]);
  if (m.has("actuators")) {
    const auto acts = m["actuators"];
    acts.expectMap();
    for (const auto& joint : acts.keys()) {
      const auto a = acts[joint];
      a.expectMap({"rotor_inertia", "gear_ratio"});
      multibody::Actuator actuator;
      if (a.has("rotor_inertia")) actuator.rotorInertia = a["rotor_inertia"].number();
      if (a.has("gear_ratio")) actuator.gearRatio = a["gear_ratio"].number();
      if (actuator.rotorInertia < 0) a["rotor_inertia"].fail("must be >= 0");
      load.actuators[joint] = actuator;
    }
  }
  return load;
}

void readTrajectory(const YamlView& t, TrajectorySpec& spec) {
  t.expectMap({"degree", "control_points", "samples", "final_time", "zero_end_acceleration",
               "initial_perturbation", "seed"});
  if (t.has("degree")) spec.degree = t["degree"].integer();
  // The initial guess has zero end velocity and acceleration, which needs degree 2 or more.
  if (spec.degree < 2 || spec.degree > 7) t["degree"].fail("must be between 2 and 7");
  if (t.has("control_points")) spec.controlPoints = t["control_points"].integer();
  if (t.has("zero_end_acceleration"))
    spec.zeroEndAcceleration = t["zero_end_acceleration"].boolean();
  // The initial guess fixes three control points at each end, the boundary map two (three).
  const int fixed = 6;
  if (spec.controlPoints < std::max(spec.degree + 1, fixed + 1) ||
      spec.controlPoints > kMaxControlPoints)
    (t.has("control_points") ? t["control_points"] : t)
        .fail("control_points must be between " +
              std::to_string(std::max(spec.degree + 1, fixed + 1)) + " (degree " +
              std::to_string(spec.degree) + ", " + std::to_string(fixed) +
              " fixed at the ends by the initial guess) and " + std::to_string(kMaxControlPoints));
  if (t.has("samples")) spec.samples = t["samples"].integer();
  if (spec.samples < 3 || spec.samples > kMaxSamples)
    t["samples"].fail("must be between 3 and " + std::to_string(kMaxSamples) + " (resource cap)");
  if (t.has("final_time")) {
    const auto f = t["final_time"];
    if (f.isScalar()) {
      spec.finalTime.free = false;
      spec.finalTime.value = finalTimeValue(f);
    } else {
      f.expectMap({"free", "value", "initial", "min", "max"});
      spec.finalTime.free = f.has("free") && f["free"].boolean();
      if (spec.finalTime.free) {
        if (f.has("value")) f["value"].fail("a free final time has 'initial', 'min', 'max'");
        if (f.has("initial")) spec.finalTime.value = finalTimeValue(f["initial"]);
        if (f.has("min")) spec.finalTime.lower = finalTimeValue(f["min"]);
        if (f.has("max")) spec.finalTime.upper = finalTimeValue(f["max"]);
        if (!(spec.finalTime.lower < spec.finalTime.upper)) f.fail("min must be below max");
        if (spec.finalTime.value < spec.finalTime.lower ||
            spec.finalTime.value > spec.finalTime.upper)
          f.fail("initial must lie within [min, max]");
      } else {
        if (!f.has("value")) f.fail("a fixed final time needs 'value' (or write final_time: 2.0)");
        spec.finalTime.value = finalTimeValue(f["value"]);
      }
    }
  }
  if (t.has("initial_perturbation")) {
    spec.initialPerturbation = t["initial_perturbation"].number();
    if (spec.initialPerturbation < 0) t["initial_perturbation"].fail("must be >= 0");
  }
  if (t.has("seed")) spec.seed = static_cast<unsigned>(t["seed"].integer());
}

// With zero end acceleration q̇ = q̈ = 0 at both ends, so the drives must hold the arm still
// against gravity there: a torque limit below that static torque leaves nothing feasible, which
// no solver should be asked to find out.
void checkHoldable(const YamlView& where, const char* end, const Eigen::VectorXd& q,
                   const LimitSet& limits, const multibody::Model& model) {
  multibody::Data data(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nq());
  multibody::computeTorques(model, data, q, zero, zero);
  for (int i = 0; i < model.nq(); ++i) {
    if (std::abs(data.tau[i]) <= limits.effort[i]) continue;
    const char* unit = model.joints[i].type == multibody::JointType::Prismatic ? " N" : " N m";
    char needed[64];
    std::snprintf(needed, sizeof needed, "%.4g%s", std::abs(data.tau[i]), unit);
    char limit[64];
    std::snprintf(limit, sizeof limit, "%.4g%s", limits.effort[i], unit);
    where.fail("joint '" + model.joints[i].name + "' needs " + needed + " to hold the " + end +
               " against gravity (qd = qdd = 0 there with trajectory.zero_end_acceleration), "
               "more than its effort limit " +
               limit + ": nothing is feasible");
  }
}

constexpr int kMaxParameterNodes = 10000;

std::string toJson(const YAML::Node& node, const YamlView& where, int depth, int& budget) {
  if (depth > 32 || --budget < 0)
    where.fail("parameters nest deeper than 32 levels or hold more than " +
               std::to_string(kMaxParameterNodes) + " values (aliases included)");
  // Scalars become numbers when they read as one (pi expressions included) so plugins get
  // typed parameters; everything else keeps its YAML shape.
  // The file is checked for UTF-8 as a whole, yet yaml-cpp can turn control bytes in a plain
  // scalar into bytes that are not UTF-8, and the JSON writer throws on those (found by
  // fuzz_problem_file: tests/fuzz/regressions/problem_file/control_bytes_in_cost_parameter.yaml).
  const auto text = [&where](const std::string& value) -> const std::string& {
    if (firstInvalidUtf8(value) != std::string_view::npos)
      where.fail("text '" + value + "' is not valid UTF-8 once its YAML escapes are applied");
    return value;
  };
  nlohmann::json out;
  if (node.IsMap()) {
    out = nlohmann::json::object();
    for (const auto& item : node)
      out[text(item.first.Scalar())] =
          nlohmann::json::parse(toJson(item.second, where, depth + 1, budget));
  } else if (node.IsSequence()) {
    out = nlohmann::json::array();
    for (const auto& item : node)
      out.push_back(nlohmann::json::parse(toJson(item, where, depth + 1, budget)));
  } else if (node.IsScalar()) {
    double value = 0.0;
    const std::string& s = node.Scalar();
    if (node.Tag() != "!" && parseNumberExpression(s, value)) {
      out = value;
      if (std::floor(value) == value && s.find_first_of(".eE") == std::string::npos &&
          s.find("pi") == std::string::npos && std::abs(value) < 1e15)
        out = static_cast<long long>(value);
    } else if (s == "true" || s == "false") {
      out = s == "true";
    } else {
      out = text(s);
    }
  }
  return out.dump();
}

void readSolver(const YamlView& s, TaskSpec& spec) {
  s.expectMap({"backend", "options", "derivatives", "hessian", "starts", "start_perturbation"});
  if (s.has("backend")) spec.solver = s["backend"].string();
  const auto names = solvers::solverNames();
  if (std::find(names.begin(), names.end(), spec.solver) == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    (s.has("backend") ? s["backend"] : s)
        .fail("unknown backend '" + spec.solver + "' (known: " + list + ")");
  }
  if (s.has("derivatives")) {
    const std::string d = s["derivatives"].string();
    if (d != "exact" && d != "finite_difference" && d != "check")
      s["derivatives"].fail("expected 'exact', 'finite_difference' or 'check'");
    spec.finiteDifferences = d == "finite_difference";
    spec.checkCostDerivatives = d == "check";
  }
  if (s.has("hessian")) {
    const std::string h = s["hessian"].string();
    if (h == "exact")
      spec.hessian = HessianApproximation::Exact;
    else if (h == "partitioned_sr1")
      spec.hessian = HessianApproximation::PartitionedSr1;
    else if (h == "limited_memory")
      spec.hessian = HessianApproximation::LimitedMemory;
    else
      s["hessian"].fail("expected 'exact', 'partitioned_sr1' or 'limited_memory'");
  }
  if (s.has("starts")) {
    spec.starts.count = s["starts"].integer();
    if (spec.starts.count < 1 || spec.starts.count > kMaxStarts)
      s["starts"].fail("must be between 1 and " + std::to_string(kMaxStarts));
  }
  if (s.has("start_perturbation")) {
    spec.starts.perturbation = s["start_perturbation"].number();
    if (!(spec.starts.perturbation >= 0)) s["start_perturbation"].fail("must be >= 0");
  }
  auto& o = spec.solverOptions;
  if (!s.has("options")) return;
  const auto opts = s["options"];
  opts.expectMap();
  for (const auto& key : opts.keys()) {
    const auto v = opts[key];
    namespace k = solvers::options;
    if (key == k::kTolerance)
      o.tolerance = v.positive();
    else if (key == k::kConstraintTolerance)
      o.constraintTolerance = v.positive();
    else if (key == k::kMaxIterations)
      o.maxIterations = v.integer();
    else if (key == k::kMaxWallTime)
      o.maxWallTime = v.positive();
    else if (key == k::kPrintLevel)
      o.printLevel = v.integer();
    else if (key == k::kRestarts)
      o.restarts = v.integer();
    else if (key.rfind(k::kIpoptPrefix, 0) == 0 || key.rfind(k::kNloptPrefix, 0) == 0)
      o.backendOptions[key] = v.string();
    else
      v.fail(std::string("unknown solver option (known: ") + k::kTolerance + ", " +
             k::kConstraintTolerance + ", " + k::kMaxIterations + ", " + k::kMaxWallTime + ", " +
             k::kPrintLevel + ", " + k::kRestarts + ", ipopt.<name>, nlopt.<name>)");
  }
  try {
    solvers::makeSolver(spec.solver)->checkOptions(o);
  } catch (const InputError& e) {
    opts.fail(e.what());
  }
}

}  // namespace

ParsedProblem parseProblemText(const std::string& text, const std::string& path,
                               const std::vector<std::string>& overrides) {
  // An override is named by its position: quoting it would put the bad bytes in the message.
  for (std::size_t i = 0; i < overrides.size(); ++i)
    if (const std::string problem = utf8Problem(overrides[i]); !problem.empty())
      throw InputError(path + ": override " + std::to_string(i + 1) + ": " +
                       problem.substr(problem.find(' ') + 1));
  // The JSON writer behind plugin parameters and summaries throws on bytes that are not
  // UTF-8, too late to name the line; loadYaml() refuses them first.
  YAML::Node root = loadYaml(text, path);
  for (const auto& o : overrides) applyOverride(root, o, path);
  const YamlView top(root, path, "");
  if (!root.IsMap())
    top.fail("a problem file is a mapping with keys model, trajectory, start, goal, cost");
  top.expectMap({"name", "model", "trajectory", "start", "goal", "support_points", "limits",
                 "constraints", "cost", "solver", "verify", "workspace", "via_points"});

  ParsedProblem out;
  TaskSpec& spec = out.spec;
  spec.file = path;
  spec.name = top.has("name") ? top["name"].string() : fs::path(path).stem().string();

  const auto m = top["model"];
  spec.load = modelOptions(m);
  const fs::path base = fs::absolute(fs::path(path)).parent_path();
  fs::path urdf = m["urdf"].string();
  if (urdf.is_relative()) urdf = base / urdf;
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(urdf, ec);
  spec.urdf = ec ? urdf.string() : canonical.string();
  const auto status = fs::status(spec.urdf, ec);
  if (status.type() == fs::file_type::not_found) m["urdf"].fail("no such file: " + spec.urdf);
  if (ec) m["urdf"].fail("cannot read " + spec.urdf + " (" + ec.message() + ")");
  if (status.type() == fs::file_type::directory)
    m["urdf"].fail(spec.urdf + " is a folder, not a URDF file");
  if (status.type() != fs::file_type::regular)
    m["urdf"].fail(spec.urdf + " is not a regular file (a device, pipe or socket)");
  out.model = multibody::loadUrdf(spec.urdf, spec.load);
  const auto& model = out.model;

  if (top.has("trajectory")) readTrajectory(top["trajectory"], spec.trajectory);
  // Torque rows are dense in the joints: the Jacobian grows with samples x J^2 x (p + 1).
  const double jacobianEntries = static_cast<double>(spec.trajectory.samples) * model.nq() *
                                 model.nq() * (spec.trajectory.degree + 1);
  if (jacobianEntries > kMaxJacobianEntries)
    (top.has("trajectory") && top["trajectory"].has("samples") ? top["trajectory"]["samples"] : top)
        .fail(std::to_string(spec.trajectory.samples) + " samples on " +
              std::to_string(model.nq()) + " joints need " +
              std::to_string(static_cast<long long>(jacobianEntries)) +
              " Jacobian entries, over the resource cap of " +
              std::to_string(static_cast<long long>(kMaxJacobianEntries)));
  if (top.has("limits")) {
    const auto l = top["limits"];
    spec.limits = detail::readLimitsSection(model, &l, path, true);
  } else {
    spec.limits = detail::readLimitsSection(model, nullptr, path, true);
  }
  // The jerk hull lives on the third hodograph, which a degree-2 spline does not have.
  for (int i = 0; i < model.nq(); ++i)
    if (std::isfinite(spec.limits.jerk[i]) && spec.trajectory.degree < 3)
      top["limits"][model.joints[i].name]["jerk"].fail(
          "a jerk limit needs trajectory.degree 3 or more (it is " +
          std::to_string(spec.trajectory.degree) + ")");
  detail::readEnds(top["start"], top["goal"], model, spec);

  if (top.has("workspace"))
    spec.workspace = detail::readWorkspace(top["workspace"], model, spec.start);

  if (top.has("support_points")) {
    const auto sp = top["support_points"];
    if (!sp.isSequence()) sp.fail("expected a list of {time, q}");
    for (std::size_t i = 0; i < sp.size(); ++i) {
      const auto p = sp.at(i);
      p.expectMap({"time", "q"});
      SupportPoint point;
      point.time = p["time"].number();
      if (!(point.time > 0.0 && point.time < 1.0))
        p["time"].fail("normalized time must lie in (0, 1)");
      if (!spec.supports.empty() && point.time <= spec.supports.back().time)
        p["time"].fail("support times must increase");
      point.q = jointVector(p["q"], model);
      checkInside(p["q"], point.q, spec.limits, model);
      spec.supports.push_back(point);
    }
  }
  if (top.has("via_points"))
    spec.viaPoints = detail::readViaPoints(top["via_points"], model, spec.start, spec.goal,
                                           spec.limits, spec.supports);
  {
    const int room = spec.trajectory.controlPoints - 6;
    if (static_cast<int>(spec.supports.size()) > room)
      top[top.has("via_points") ? "via_points" : "support_points"].fail(
          std::to_string(spec.supports.size()) + " support points, but " +
          std::to_string(spec.trajectory.controlPoints) + " control points take at most " +
          std::to_string(room));
  }

  if (top.has("constraints")) {
    const auto c = top["constraints"];
    c.expectMap({"position", "velocity", "torque", "position_hull", "velocity_hull"});
    auto& cs = spec.constraints;
    if (c.has("position")) cs.position = c["position"].boolean();
    if (c.has("velocity")) cs.velocity = c["velocity"].boolean();
    if (c.has("torque")) cs.torque = c["torque"].boolean();
    if (c.has("position_hull")) cs.positionHull = c["position_hull"].boolean();
    if (c.has("velocity_hull")) cs.velocityHull = c["velocity_hull"].boolean();
  }
  if (spec.trajectory.zeroEndAcceleration && spec.constraints.torque) {
    checkHoldable(top["start"], "start", spec.start, spec.limits, model);
    checkHoldable(top["goal"], "goal", spec.goal, spec.limits, model);
  }

  const auto c = top["cost"];
  c.expectMap({"plugin", "parameters"});
  spec.cost.plugin = c["plugin"].string();
  spec.cost.where.section = c.where();
  if (c.has("parameters")) {
    const auto p = c["parameters"];
    if (!p.isMap() && !p.node().IsNull()) p.fail("expected a mapping of parameter names to values");
    int budget = kMaxParameterNodes;
    spec.cost.parametersJson = p.isMap() ? toJson(p.node(), p, 0, budget) : "{}";
    spec.cost.where.section = p.where();
    if (p.isMap())
      for (const auto& key : p.keys()) spec.cost.where.keys.emplace_back(key, p[key].where());
  }

  if (top.has("solver"))
    readSolver(top["solver"], spec);
  else
    readSolver(YamlView(YAML::Node(YAML::NodeType::Map), path, "solver"), spec);

  if (top.has("verify")) {
    const auto v = top["verify"];
    v.expectMap({"density", "refine", "max_rounds", "tolerance"});
    auto& vs = spec.verify;
    if (v.has("density")) vs.density = v["density"].integer();
    if (vs.density < 10 ||
        static_cast<long>(vs.density) * spec.trajectory.samples > 10L * kMaxSamples)
      v["density"].fail("must be at least 10, and density x samples at most " +
                        std::to_string(10 * kMaxSamples));
    if (v.has("refine")) vs.refine = v["refine"].boolean();
    if (v.has("max_rounds")) vs.maxRounds = v["max_rounds"].integer();
    if (vs.maxRounds < 0 || vs.maxRounds > 20) v["max_rounds"].fail("must be between 0 and 20");
    if (v.has("tolerance")) vs.tolerance = v["tolerance"].positive();
  }
  return out;
}

ParsedProblem parseProblemFile(const std::string& path, const std::vector<std::string>& overrides) {
  return parseProblemText(readTextFile(path, 1u << 20), path, overrides);
}

}  // namespace pemo::tasks
