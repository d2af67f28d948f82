#include "summary_json.hpp"

#include <cmath>
#include <string>

#include "pemo/core/version.hpp"
#include "pemo/multibody/kernel_path.hpp"
#include "pemo/tasks/multi_start.hpp"
#include "pemo/tasks/task_links.hpp"

#include <Eigen/Geometry>

namespace pemo::app {
namespace {

Json vectorJson(const Eigen::VectorXd& v) {
  Json array = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) array.push_back(jsonNumber(v(i)));
  return array;
}

Json violationJson(const tasks::Violation& v, const std::vector<std::string>& joints) {
  const bool known = v.joint >= 0 && v.joint < static_cast<int>(joints.size());
  return {{"value", jsonNumber(v.value)},
          {"time", jsonNumber(v.time)},
          {"joint", known ? Json(joints[static_cast<std::size_t>(v.joint)]) : Json(nullptr)}};
}

// Metres outside a workspace bound; `bound` is its index in the problem's list.
Json workspaceJson(const tasks::Violation& v, const tasks::TaskSpec& spec) {
  const bool known = v.joint >= 0 && v.joint < static_cast<int>(spec.workspace.size());
  return {{"value", jsonNumber(v.value)},
          {"time", jsonNumber(v.time)},
          {"bound", known ? Json(v.joint) : Json(nullptr)},
          {"link",
           known ? Json(spec.workspace[static_cast<std::size_t>(v.joint)].link) : Json(nullptr)}};
}

// A pose target and the error a solution leaves.
Json poseTargetJson(const tasks::PoseTarget& target, const tasks::PoseError& error) {
  Json pose = {{"link", target.link},
               {"point", vectorJson(target.point)},
               {"position", vectorJson(target.position)},
               {"position_tolerance", jsonNumber(target.positionTolerance)},
               {"position_error", jsonNumber(error.position)}};
  if (target.hasOrientation) {
    const Eigen::Quaterniond rotation(target.rotation);
    pose["quaternion"] = {rotation.w(), rotation.x(), rotation.y(), rotation.z()};
    pose["orientation_tolerance"] = jsonNumber(target.orientationTolerance);
    pose["orientation_error"] = jsonNumber(error.orientation);
  }
  return pose;
}

// A pose target and how far the solution's q at @p t [s] leaves it.
Json poseJson(const tasks::Task& task, const tasks::PoseTarget& target,
              const tasks::TaskResult& result, double t) {
  return poseTargetJson(target,
                        tasks::poseError(task.model, target, result.trajectory.position(t)));
}

// Each via point, when the solution passes it and how far from it. `time` is normalized, the
// solved one for a free time (`free_time`, which started at `initial_time`).
Json viaPointsJson(const tasks::Task& task, const tasks::TaskResult& result) {
  Json out = Json::array();
  const auto errors =
      tasks::viaPointErrors(task.model, task.spec, result.trajectory, result.viaTimes);
  const auto joints = task.model.jointNames();
  for (std::size_t i = 0; i < errors.size(); ++i) {
    const auto& via = task.spec.viaPoints[i];
    Json entry;
    if (via.isJoints()) {
      Json q = Json::object();
      for (std::size_t j = 0; j < joints.size(); ++j)
        if (!std::isnan(via.q[static_cast<Eigen::Index>(j)]))
          q[joints[j]] = jsonNumber(via.q[static_cast<Eigen::Index>(j)]);
      entry = {{"q", q},
               {"tolerance", jsonNumber(via.jointTolerance)},
               {"joint_error", jsonNumber(errors[i].joints)}};
    } else {
      entry = poseTargetJson(via.pose, errors[i].pose);
    }
    const double tau = result.viaTimes[static_cast<Eigen::Index>(i)];
    entry["time"] = jsonNumber(tau);
    entry["time_s"] = jsonNumber(tau * result.trajectory.finalTime());
    entry["free_time"] = via.freeTime;
    if (via.freeTime) entry["initial_time"] = jsonNumber(via.time);
    out.push_back(entry);
  }
  return out;
}

Json optimalityJson(const solvers::Optimality& o) {
  const auto& t = o.tolerances;
  return {{"certified", o.certified},
          {"multipliers", solvers::toString(o.multipliers)},
          {"stationarity", jsonNumber(o.stationarity)},
          {"complementarity", jsonNumber(o.complementarity)},
          {"sign", jsonNumber(o.sign)},
          {"stationarity_scale", jsonNumber(o.scale)},
          {"active_rows", o.activeRows},
          {"active_bounds", o.activeBounds},
          {"tolerances",
           {{"stationarity", jsonNumber(t.stationarity)},
            {"complementarity", jsonNumber(t.complementarity)},
            {"sign", jsonNumber(t.sign)},
            {"active", jsonNumber(t.active)}}},
          {"failure", o.failure()},
          {"not_checked", o.notChecked.empty() ? Json() : Json(o.notChecked)}};
}

Json continuationsJson(const std::vector<tasks::Continuation>& continuations) {
  Json list = Json::array();
  for (const auto& c : continuations)
    list.push_back({{"round", c.round},
                    {"tolerance", jsonNumber(c.restart.tolerance)},
                    {"before", c.restart.before},
                    {"status", c.restart.status},
                    {"after", c.restart.after},
                    {"iterations", c.restart.iterations},
                    {"variant", c.restart.variant}});
  return list;
}

}  // namespace

Json jsonNumber(double value) {
  return std::isfinite(value) ? Json(value) : Json(nullptr);
}

namespace {

// Every start of the solve: one, unless spec.starts.count > 1.
Json startsJson(const tasks::Task& task, const tasks::TaskResult& result) {
  const auto starts =
      result.starts.empty()
          ? std::vector<tasks::StartRecord>{tasks::startRecord(task.spec, 0, result)}
          : result.starts;
  Json list = Json::array();
  for (const auto& s : starts)
    list.push_back({{"index", s.index},
                    {"seed", s.seed},
                    {"perturbation", jsonNumber(s.perturbation)},
                    {"status", s.status},
                    {"success", s.success},
                    {"objective", jsonNumber(s.objective)},
                    {"final_time", jsonNumber(s.finalTime)},
                    {"iterations", s.iterations},
                    {"solve_time_s", jsonNumber(s.solveTime)}});
  return list;
}

}  // namespace

Json summaryJson(const tasks::Task& task, const tasks::TaskResult& result) {
  const auto& spec = task.spec;
  const auto joints = task.model.jointNames();
  const auto& solve = result.solve;

  Json locked = Json::object();
  for (const auto& [name, value] : task.model.locked) locked[name] = jsonNumber(value);
  Json actuators = Json::object();
  for (const auto& joint : task.model.joints)
    actuators[joint.name] = {{"rotor_inertia", jsonNumber(joint.actuator.rotorInertia)},
                             {"gear_ratio", jsonNumber(joint.actuator.gearRatio)}};

  const auto& trajectory = result.trajectory;
  Json coefficients = Json::object();
  for (int j = 0; j < trajectory.numJoints(); ++j)
    coefficients[joints[static_cast<std::size_t>(j)]] =
        vectorJson(trajectory.controlPoints().row(j).transpose());

  Json cost = {{"name", nullptr}, {"version", nullptr}, {"value", jsonNumber(result.cost)}};
  if (task.cost) {
    cost["name"] = task.cost->library().name();
    cost["version"] = task.cost->library().version();
  }

  const auto& ev = solve.evaluations;
  return {
      {"problem", spec.name},
      {"problem_file", spec.file},
      {"solver", spec.solver},
      {"status", solvers::toString(solve.status)},
      {"success", result.success(spec.verify.tolerance)},
      {"message", solve.message},
      {"backend_code", solve.backendCode},
      {"backend_message", solve.backendMessage},
      {"objective", jsonNumber(result.cost)},
      {"final_time", jsonNumber(trajectory.finalTime())},
      {"iterations", result.iterations},
      {"evaluations", result.evaluations},
      {"evaluation_counts",
       {{"objective", ev.objective},
        {"gradient", ev.gradient},
        {"constraints", ev.constraints},
        {"jacobian", ev.jacobian},
        {"value_calls", ev.valueCalls},
        {"derivative_calls", ev.derivativeCalls}}},
      {"solve_time_s", jsonNumber(result.solveTime)},
      {"evaluation_time_s", jsonNumber(result.evaluationTime)},
      {"rounds", result.rounds},
      {"best_start", result.bestStart},
      {"starts", startsJson(task, result)},
      {"joints", joints},
      {"limits",
       {{"position_min", vectorJson(spec.limits.lower)},
        {"position_max", vectorJson(spec.limits.upper)},
        {"velocity", vectorJson(spec.limits.velocity)},
        {"torque", vectorJson(spec.limits.effort)},
        {"acceleration", vectorJson(spec.limits.acceleration)},
        {"jerk", vectorJson(spec.limits.jerk)}}},
      {"max_violation",
       {{"position", violationJson(result.verification.position, joints)},
        {"velocity", violationJson(result.verification.velocity, joints)},
        {"torque", violationJson(result.verification.torque, joints)},
        {"acceleration", violationJson(result.verification.acceleration, joints)},
        {"jerk", violationJson(result.verification.jerk, joints)},
        {"workspace", workspaceJson(result.verification.workspace, task.spec)},
        {"worst", jsonNumber(result.verification.worst())},
        {"grid_points", result.verification.gridPoints},
        {"maxima_searched", result.verification.peaksSearched},
        {"tolerance", jsonNumber(spec.verify.tolerance)}}},
      {"start_pose", spec.hasStartPose ? poseJson(task, spec.startPose, result, 0.0) : nullptr},
      {"goal_pose", spec.hasGoalPose
                        ? poseJson(task, spec.goalPose, result, result.trajectory.finalTime())
                        : nullptr},
      {"via_points", viaPointsJson(task, result)},
      {"optimality", optimalityJson(solve.optimality)},
      {"continuations", continuationsJson(result.continuations)},
      {"cost", cost},
      {"urdf", spec.urdf},
      {"locked", locked},
      {"gravity", vectorJson(task.model.gravity)},
      {"actuators", actuators},
      {"start", vectorJson(spec.start)},
      // A pose goal leaves q(t_f) to the solve: the summary holds the one reached.
      {"goal",
       vectorJson(spec.hasGoalPose ? Eigen::VectorXd(trajectory.position(trajectory.finalTime()))
                                   : spec.goal)},
      {"degree", trajectory.basis().degree()},
      {"control_points", trajectory.basis().numControlPoints()},
      {"samples", spec.trajectory.samples},
      {"constraint_samples", result.constraintSamples},
      {"spline",
       {{"knots", vectorJson(trajectory.basis().knots())}, {"coefficients", coefficients}}},
      {"pemo_version", PEMO_VERSION_STRING},
      // Non-convex costs can end in another local optimum on another code path (FMA rounding).
      {"kernel_path", multibody::toString(multibody::defaultKernelPath())},
  };
}

}  // namespace pemo::app
