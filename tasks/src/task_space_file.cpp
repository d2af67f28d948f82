#include "task_space_file.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "inverse_kinematics.hpp"
#include "joint_values_file.hpp"
#include "pemo/core/error.hpp"
#include "pemo/tasks/task_links.hpp"
#include "workspace_margin.hpp"

namespace pemo::tasks::detail {
namespace {

Eigen::VectorXd numbers(const YamlView& v, int count) {
  if (!v.isSequence() || static_cast<int>(v.size()) != count)
    v.fail("expected a list of " + std::to_string(count) + " numbers");
  Eigen::VectorXd out(count);
  for (int i = 0; i < count; ++i) out[i] = v.at(static_cast<std::size_t>(i)).number();
  return out;
}

Eigen::Matrix3d readOrientation(const YamlView& o) {
  o.expectMap({"rpy", "quaternion"});
  if (o.has("rpy") == o.has("quaternion"))
    o.fail("give the orientation as one of rpy: [roll, pitch, yaw] or quaternion: [w, x, y, z]");
  if (o.has("rpy")) {
    // URDF's convention: R = Rz(yaw) Ry(pitch) Rx(roll), about fixed axes.
    const Eigen::VectorXd rpy = numbers(o["rpy"], 3);
    return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
  }
  const Eigen::VectorXd w = numbers(o["quaternion"], 4);
  if (!(w.norm() > 1e-9)) o["quaternion"].fail("the quaternion is zero");
  return Eigen::Quaterniond(w[0], w[1], w[2], w[3]).normalized().toRotationMatrix();
}

std::string printed(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// Joint values of a pose end: inverse kinematics from the entry's `guess` or else @p fallback.
Eigen::VectorXd poseJoints(const YamlView& v, const multibody::Model& model,
                           const PoseTarget& target, const Eigen::VectorXd& fallback,
                           const LimitSet& limits) {
  Eigen::VectorXd guess = fallback;
  if (v.has("guess")) {
    guess = jointVector(v["guess"], model);
    checkInside(v["guess"], guess, limits, model);
  }
  return reachPoseTarget(v["position"], model, target, guess, limits);
}

// The middle of each joint's range, 0 clamped into it where the range is unbounded.
Eigen::VectorXd middle(const LimitSet& limits) {
  const Eigen::Index n = limits.lower.size();
  Eigen::VectorXd q(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double lo = limits.lower[i], up = limits.upper[i];
    q[i] = std::isfinite(lo) && std::isfinite(up) ? 0.5 * (lo + up) : std::clamp(0.0, lo, up);
  }
  return q;
}

std::string linkName(const YamlView& v, const multibody::Model& model) {
  const std::string link = v.string();
  try {
    model.linkFrame(link);
  } catch (const Error&) {
    v.fail("unknown link '" + link + "' of " + model.source);
  }
  return link;
}

// The keys of a pose target; `tolerance` a number is the position's.
PoseTarget poseFields(const YamlView& v, const multibody::Model& model) {
  PoseTarget target;
  target.link = linkName(v["link"], model);
  if (v.has("point")) target.point = numbers(v["point"], 3);
  target.position = numbers(v["position"], 3);
  if (v.has("orientation")) {
    target.hasOrientation = true;
    target.rotation = readOrientation(v["orientation"]);
  }
  if (v.has("tolerance") && !v["tolerance"].isMap()) {
    target.positionTolerance = v["tolerance"].number();
    if (!(target.positionTolerance >= 0.0)) v["tolerance"].fail("must be >= 0 [m]");
  } else if (v.has("tolerance")) {
    const YamlView t = v["tolerance"];
    t.expectMap({"position", "orientation"});
    if (t.has("position")) {
      target.positionTolerance = t["position"].number();
      if (!(target.positionTolerance >= 0.0)) t["position"].fail("must be >= 0 [m]");
    }
    if (t.has("orientation")) {
      target.orientationTolerance = t["orientation"].number();
      if (!(target.orientationTolerance >= 0.0 && target.orientationTolerance < M_PI / 2))
        t["orientation"].fail("must lie in [0, pi/2) [rad]");
    }
  }
  return target;
}

// The normalized time of every entry of the `via_points` list (checked to be maps of the right
// keys): its `time`, or for a free one (none given) its initial guess, evenly spaced between its
// neighbours in the list (0, the given times, 1).
std::vector<double> viaTimes(const YamlView& v) {
  std::vector<double> times(v.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const YamlView e = v.at(i);
    if (e.isMap() && e.has("q"))
      e.expectMap({"q", "time", "tolerance"});
    else
      e.expectMap({"link", "point", "position", "orientation", "tolerance", "time"});
    if (!e.has("time")) continue;
    times[i] = e["time"].number();
    if (!(times[i] > 0.0 && times[i] < 1.0)) e["time"].fail("normalized time must lie in (0, 1)");
  }
  for (std::size_t i = 0; i < times.size();) {
    if (!std::isnan(times[i])) {
      ++i;
      continue;
    }
    std::size_t end = i;  // free entries i..end-1 between two given times (or 0 and 1)
    while (end < times.size() && std::isnan(times[end])) ++end;
    const double a = i > 0 ? times[i - 1] : 0.0;
    const double b = end < times.size() ? times[end] : 1.0;
    const double step = (b - a) / static_cast<double>(end - i + 1);
    if (step < kViaTimeGap)
      v.at(i).fail("a free via time needs " + printed(kViaTimeGap) +
                   " of normalized time to each neighbour, and its neighbours' times " +
                   printed(a) + " and " + printed(b) + " leave no room for it");
    for (std::size_t k = i; k < end; ++k) times[k] = a + step * static_cast<double>(k - i + 1);
    i = end;
  }
  return times;
}

}  // namespace

void readEnds(const YamlView& start, const YamlView& goal, const multibody::Model& model,
              TaskSpec& spec) {
  const LimitSet& limits = spec.limits;
  spec.hasStartPose = isPoseTarget(start);
  spec.hasGoalPose = isPoseTarget(goal);
  if (!spec.hasGoalPose) {
    spec.goal = jointVector(goal, model);
    checkInside(goal, spec.goal, limits, model);
  }
  if (spec.hasStartPose) {
    spec.startPose = readPoseTarget(start, model);
    spec.start = poseJoints(start, model, spec.startPose,
                            spec.hasGoalPose ? middle(limits) : spec.goal, limits);
  } else {
    spec.start = jointVector(start, model);
    checkInside(start, spec.start, limits, model);
  }
  if (spec.hasGoalPose) {
    spec.goalPose = readPoseTarget(goal, model);
    spec.goal = poseJoints(goal, model, spec.goalPose, spec.start, limits);
  }
}

bool isPoseTarget(const YamlView& v) {
  return v.isMap() && v.has("link");
}

PoseTarget readPoseTarget(const YamlView& v, const multibody::Model& model) {
  v.expectMap({"link", "point", "position", "orientation", "tolerance", "guess"});
  return poseFields(v, model);
}

Eigen::VectorXd reachPoseTarget(const YamlView& v, const multibody::Model& model,
                                const PoseTarget& target, const Eigen::VectorXd& guess,
                                const LimitSet& limits) {
  const IkResult ik = solveInverseKinematics(model, target, guess, limits.lower, limits.upper);
  if (!ik.reached)
    v.fail("link '" + target.link + "' cannot reach this pose within the joint limits (closest " +
           printed(ik.positionError) + " m" +
           (target.hasOrientation ? ", " + printed(ik.orientationError) + " rad" : "") + " away)");
  return ik.q;
}

std::vector<ViaPoint> readViaPoints(const YamlView& v, const multibody::Model& model,
                                    const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                    const LimitSet& limits, std::vector<SupportPoint>& supports) {
  if (!v.isSequence()) v.fail("expected a list of {link, position, time} or {q, time}");
  const std::vector<double> times = viaTimes(v);
  std::vector<ViaPoint> vias;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const YamlView e = v.at(i);
    ViaPoint via;
    via.time = times[i];
    via.freeTime = !e.has("time");
    for (const SupportPoint& s : supports) {
      if (std::abs(s.time - via.time) >= 1e-9) continue;
      if (via.freeTime)
        e.fail("its initial time " + printed(via.time) +
               " (evenly spaced between its neighbours) is another support or via point's; give "
               "it a time");
      e["time"].fail("another support or via point is at this time");
    }
    const Eigen::VectorXd line = start + via.time * (goal - start);
    Eigen::VectorXd q;
    if (e.has("q")) {
      via.q = someJoints(e["q"], model);
      if (via.q.array().isNaN().all()) e["q"].fail("expected at least one {joint: value}");
      checkInside(e["q"], via.q, limits, model);
      if (e.has("tolerance")) {
        via.jointTolerance = e["tolerance"].number();
        if (!(via.jointTolerance >= 0.0)) e["tolerance"].fail("must be >= 0 [rad | m]");
      }
      q = via.q.array().isNaN().select(line, via.q);
    } else {
      via.pose = poseFields(e, model);
      q = reachPoseTarget(e["position"], model, via.pose, line, limits);
    }
    supports.push_back({via.time, q});
    vias.push_back(via);
  }
  std::sort(supports.begin(), supports.end(),
            [](const SupportPoint& a, const SupportPoint& b) { return a.time < b.time; });
  return vias;
}

std::vector<WorkspaceBound> readWorkspace(const YamlView& v, const multibody::Model& model,
                                          const Eigen::VectorXd& start) {
  if (!v.isSequence()) v.fail("expected a list of {link, point, plane | box}");
  std::vector<WorkspaceBound> bounds;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const YamlView e = v.at(i);
    e.expectMap({"link", "point", "plane", "box"});
    WorkspaceBound b;
    b.link = linkName(e["link"], model);
    if (e.has("point")) b.point = numbers(e["point"], 3);
    if (e.has("plane") == e.has("box"))
      e.fail("give one of plane: {point, normal} or box: {min, max}");
    b.box = e.has("box");
    if (b.box) {
      const YamlView box = e["box"];
      box.expectMap({"min", "max"});
      const auto corner = [&](const char* key, double none) {
        Eigen::Vector3d c = Eigen::Vector3d::Constant(none);
        if (!box.has(key)) return c;
        const YamlView list = box[key];
        if (!list.isSequence() || list.size() != 3) list.fail("expected a list of 3 numbers or ~");
        for (std::size_t a = 0; a < 3; ++a)
          if (!list.at(a).node().IsNull()) c[static_cast<Eigen::Index>(a)] = list.at(a).number();
        return c;
      };
      const double inf = std::numeric_limits<double>::infinity();
      b.lower = corner("min", -inf);
      b.upper = corner("max", inf);
      if (!(b.lower.array() < b.upper.array()).all())
        box.fail("min must lie below max on every axis");
    } else {
      const YamlView plane = e["plane"];
      plane.expectMap({"point", "normal"});
      const Eigen::Vector3d normal = numbers(plane["normal"], 3);
      if (!(normal.norm() > 1e-9)) plane["normal"].fail("the normal is zero");
      b.normal = normal.normalized();
      b.offset = b.normal.dot(Eigen::Vector3d(numbers(plane["point"], 3)));
    }
    const Eigen::MatrixXd q = start;
    const double margin = workspaceMargin(
        b, tasks::linkPositions(model, {b.link, workspaceFrame(model, b)}, q).col(0));
    if (margin < 0.0)
      e.fail("the start puts link '" + b.link + "' " + printed(-margin) +
             " m outside this bound, which no motion can undo");
    bounds.push_back(b);
  }
  return bounds;
}

}  // namespace pemo::tasks::detail
