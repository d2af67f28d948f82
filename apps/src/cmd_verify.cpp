// `pemo verify URDF TRAJECTORY`: any tool's trajectory checked against the robot's limits on a
// dense grid between its points, torques from pemo's dynamics (rotors included).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <utility>

#include "commands.hpp"
#include "model_arguments.hpp"
#include "pemo/core/error.hpp"
#include "pemo/core/exit_status.hpp"
#include "pemo/multibody/urdf.hpp"
#include "pemo/tasks/limits_file.hpp"
#include "pemo/tasks/verification.hpp"
#include "piecewise_motion.hpp"
#include "summary_json.hpp"

namespace pemo::app {
namespace {

struct VerifyArgs {
  ModelArguments model;
  std::string trajectory;
  std::string limits;
  int density = 10;
  int minPoints = 2000;
  double tolerance = 1e-6;
  bool json = false;
};

// The given points with their joints in model order; every model joint must be there.
GivenTrajectory inModelOrder(const GivenTrajectory& g, const multibody::Model& model) {
  for (const auto& name : g.joints)
    if (std::find_if(model.joints.begin(), model.joints.end(), [&](const multibody::Joint& j) {
          return j.name == name;
        }) == model.joints.end())
      throw InputError(g.file + ": joint '" + name + "' is not an active joint of " + model.source +
                       (model.locked.count(name) ? " (it is locked)" : ""));
  GivenTrajectory out = g;
  out.joints = model.jointNames();
  for (int j = 0; j < model.nq(); ++j) {
    const auto it = std::find(g.joints.begin(), g.joints.end(), out.joints[j]);
    if (it == g.joints.end())
      throw InputError(g.file + ": no positions of joint '" + out.joints[j] + "' of " +
                       model.source + " (lock it with --lock to hold it)");
    const auto from = it - g.joints.begin();
    out.q.row(j) = g.q.row(from);
    if (g.qd.cols()) out.qd.row(j) = g.qd.row(from);
    if (g.qdd.cols()) out.qdd.row(j) = g.qdd.row(from);
  }
  return out;
}

multibody::Model verifyModel(const VerifyArgs& args, const GivenTrajectory& given, Log& log) {
  multibody::LoadOptions options = args.model.toLoadOptions();
  options.log = &log;
  const bool fromFile = options.activeJoints.empty();
  if (fromFile) {
    for (const auto& name : given.joints)
      if (options.locked.count(name) == 0) options.activeJoints.push_back(name);
  }
  try {
    return multibody::loadUrdf(args.model.urdf, options);
  } catch (const InputError& e) {
    if (!fromFile) throw;
    throw InputError(given.file + ": its joints do not fit: " + e.what());
  }
}

struct Check {
  const char* kind;
  tasks::Violation worst;
  bool limited = false;
};

void runVerify(const VerifyArgs& args, Context& ctx) {
  const GivenTrajectory raw = readTrajectoryFile(args.trajectory);
  const multibody::Model model = verifyModel(args, raw, ctx.log);
  const GivenTrajectory given = inModelOrder(raw, model);
  const tasks::CheckedLimits limits =
      args.limits.empty() ? tasks::modelLimits(model) : tasks::readLimitsFile(args.limits, model);
  const PiecewiseMotion motion(given);

  // Every interval gets `density` steps, more when there are few points, so that a peak between
  // two points is found to within t_f / minPoints.
  const Eigen::Index intervals = given.t.size() - 1;
  const Eigen::Index steps =
      std::max<Eigen::Index>(args.density, (args.minPoints + intervals - 1) / intervals);
  const Eigen::Index M = intervals * steps + 1;
  const int J = model.nq();
  Eigen::VectorXd t(M);
  Eigen::MatrixXd q(J, M), qd(J, M), qdd(J, M), jerk(J, M);
  for (Eigen::Index m = 0; m < M; ++m) {
    const Eigen::Index k = std::min(m / steps, intervals - 1);
    const double h = given.t[k + 1] - given.t[k];
    t[m] = m == M - 1
               ? given.t[intervals]
               : given.t[k] + h * static_cast<double>(m - k * steps) / static_cast<double>(steps);
    motion.evaluate(t[m], q.col(m), qd.col(m), qdd.col(m), jerk.col(m));
  }
  auto samples = tasks::samplesWithDynamics(model, t, q, qd, qdd);
  samples.jerk = std::move(jerk);
  // Near-limit maxima are maximized between the grid points on the interpolated motion itself.
  const tasks::MotionAt motionAt = [&motion, &model, J](const Eigen::VectorXd& at) {
    const auto n = at.size();
    Eigen::MatrixXd aq(J, n), aqd(J, n), aqdd(J, n), ajerk(J, n);
    for (Eigen::Index m = 0; m < n; ++m)
      motion.evaluate(at[m], aq.col(m), aqd.col(m), aqdd.col(m), ajerk.col(m));
    auto s = tasks::samplesWithDynamics(model, at, std::move(aq), std::move(aqd), std::move(aqdd));
    s.jerk = std::move(ajerk);
    return s;
  };
  const auto checked = tasks::verify(samples, limits.limits, args.tolerance, motionAt);
  const auto finiteAny = [](const Eigen::VectorXd& v) { return v.array().isFinite().any(); };
  const bool bounded =
      (limits.limits.lower.array().isFinite() && limits.limits.upper.array().isFinite()).any();
  const std::vector<Check> checks = {
      {"position", checked.position, bounded},
      {"velocity", checked.velocity, finiteAny(limits.limits.velocity)},
      {"acceleration", checked.acceleration, finiteAny(limits.limits.acceleration)},
      {"jerk", checked.jerk, finiteAny(limits.limits.jerk)},
      {"torque", checked.torque, finiteAny(limits.limits.effort)},
  };
  bool holds = true;
  for (const auto& c : checks) holds = holds && (!c.limited || c.worst.value <= args.tolerance);

  const auto joints = model.jointNames();
  if (args.json) {
    Json out = {{"trajectory", given.file},
                {"urdf", model.source},
                {"joints", joints},
                {"points", given.t.size()},
                {"interpolation", toString(motion.method())},
                {"grid_points", M},
                {"maxima_searched", checked.peaksSearched},
                {"tolerance", args.tolerance},
                {"holds", holds}};
    for (const auto& c : checks)
      out["max_violation"][c.kind] =
          c.limited ? Json{{"value", c.worst.value},
                           {"time", c.worst.time},
                           {"joint", joints[static_cast<std::size_t>(c.worst.joint)]},
                           {"holds", c.worst.value <= args.tolerance}}
                    : Json(nullptr);
    std::cout << out.dump(2) << "\n";
  } else {
    std::printf(
        "%s on %s: %d joints, %lld points, %s; checked on %lld grid points and %d maxima "
        "between them\n",
        given.file.c_str(), model.source.c_str(), J, static_cast<long long>(given.t.size()),
        toString(motion.method()), static_cast<long long>(M), checked.peaksSearched);
    for (const auto& c : checks) {
      if (!c.limited) {
        std::printf("  %-12s no limit given\n", c.kind);
        continue;
      }
      std::printf("  %-12s %-9s worst normalized %+.4e at t = %.6g s, joint %s\n", c.kind,
                  c.worst.value <= args.tolerance ? "holds" : "VIOLATED", c.worst.value,
                  c.worst.time, joints[static_cast<std::size_t>(c.worst.joint)].c_str());
    }
    std::printf("%s (tolerance %.0e)\n", holds ? "all limits hold" : "some limits are violated",
                args.tolerance);
  }
  ctx.exitStatus = static_cast<int>(holds ? ExitStatus::Solved : ExitStatus::NotSolved);
}

}  // namespace

void register_verify(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<VerifyArgs>();
  auto* cmd = app.add_subcommand(
      "verify", "Check any trajectory (CSV or JointTrajectory YAML) against a robot's limits");
  addModelArguments(*cmd, args->model, true);
  cmd->add_option("trajectory", args->trajectory, "CSV (t, q.<joint>...) or JointTrajectory YAML")
      ->required()
      ->type_name("TRAJECTORY");
  cmd->add_option("--limits", args->limits, "YAML file with a limits: section replacing the URDF's")
      ->type_name("FILE");
  cmd->add_option("--density", args->density, "Grid steps per interval between given points")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--min-points", args->minPoints,
                  "Grid points over the whole trajectory, at least")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--tolerance", args->tolerance, "Normalized violation accepted")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "Print the result as JSON");
  cmd->footer(
      "Exit status: 0 every limit holds, 1 some limit is violated, 2 invalid input. Joints of the "
      "URDF not in the trajectory are held (see --lock, --active).");
  cmd->callback([args, &ctx] { runVerify(*args, ctx); });
}

}  // namespace pemo::app
