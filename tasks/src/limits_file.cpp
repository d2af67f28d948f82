#include "pemo/tasks/limits_file.hpp"

#include <cmath>
#include <limits>

#include "limits_section.hpp"
#include "pemo/core/atomic_file.hpp"
#include "pemo/core/error.hpp"
#include "yaml_view.hpp"

namespace pemo::tasks {

namespace detail {

LimitSet readLimitsSection(const multibody::Model& model, const YamlView* section,
                           const std::string& path, bool check) {
  const int n = model.nq();
  const double inf = std::numeric_limits<double>::infinity();
  LimitSet limits{Eigen::VectorXd(n),
                  Eigen::VectorXd(n),
                  Eigen::VectorXd(n),
                  Eigen::VectorXd(n),
                  Eigen::VectorXd::Constant(n, inf),
                  Eigen::VectorXd::Constant(n, inf)};
  for (int i = 0; i < n; ++i) {
    const auto& l = model.joints[i].limits;
    limits.lower[i] = l.lower;
    limits.upper[i] = l.upper;
    limits.velocity[i] = l.velocity;
    limits.effort[i] = l.effort;
  }
  if (section != nullptr) {
    section->expectMap();
    for (const auto& joint : section->keys()) {
      const auto o = (*section)[joint];
      int i = -1;
      try {
        i = model.jointIndex(joint);
      } catch (const Error&) {
        o.fail("unknown joint '" + joint + "'");
      }
      o.expectMap({"lower", "upper", "velocity", "effort", "acceleration", "jerk"});
      if (o.has("acceleration")) limits.acceleration[i] = o["acceleration"].positive();
      if (o.has("jerk")) limits.jerk[i] = o["jerk"].positive();
      // A continuous joint has no position limits (pemo reads it as unbounded and keeps no
      // position rows for it); bounding it silently would contradict the URDF.
      for (const char* bound : {"lower", "upper"})
        if (model.joints[i].continuous && o.has(bound))
          o[bound].fail("joint '" + joint +
                        "' is continuous and has no position limits (make it revolute in the "
                        "URDF to bound it)");
      if (o.has("lower")) limits.lower[i] = o["lower"].number();
      if (o.has("upper")) limits.upper[i] = o["upper"].number();
      if (o.has("velocity")) limits.velocity[i] = o["velocity"].positive();
      if (o.has("effort")) limits.effort[i] = o["effort"].positive();
      if (!(limits.lower[i] <= limits.upper[i]))
        o.fail("lower limit above upper limit: the feasible set is empty");
    }
  }
  if (!check) return limits;  // a trajectory check skips what is not limited
  for (int i = 0; i < n; ++i) {
    const std::string& name = model.joints[i].name;
    if (!std::isfinite(limits.velocity[i]) || !std::isfinite(limits.effort[i]))
      throw InputError(path + ": limits." + name + ": joint '" + name + "' of " + model.source +
                       " has no finite velocity and effort limits, which an optimized joint "
                       "needs (set them here or in the URDF <limit>)");
  }
  return limits;
}

}  // namespace detail

CheckedLimits modelLimits(const multibody::Model& model) {
  CheckedLimits out;
  out.limits = detail::readLimitsSection(model, nullptr, model.source, false);
  return out;
}

CheckedLimits readLimitsFile(const std::string& path, const multibody::Model& model) {
  const YAML::Node root = loadYaml(readTextFile(path, 1u << 20), path);
  const YamlView top(root, path, "");
  if (!root.IsMap()) top.fail("a limits file is a mapping with the key 'limits'");
  top.expectMap({"limits"});
  CheckedLimits out;
  const YamlView section = top["limits"];
  out.limits = detail::readLimitsSection(model, &section, path, false);
  return out;
}

}  // namespace pemo::tasks
