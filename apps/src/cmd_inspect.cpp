// `pemo inspect URDF`: the model pemo builds from a URDF, as JSON on stdout, so a user can see
// what was merged, locked and read from the transmissions before optimizing anything.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "model_arguments.hpp"
#include "pemo/multibody/urdf.hpp"

namespace pemo::app {
namespace {

using nlohmann::ordered_json;

ordered_json vec(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

ordered_json mat(const Eigen::Matrix3d& m) {
  return {vec(m.row(0).transpose()), vec(m.row(1).transpose()), vec(m.row(2).transpose())};
}

// JSON has no infinity: unbounded limits are null.
ordered_json bound(double value) {
  return std::isfinite(value) ? ordered_json(value) : ordered_json(nullptr);
}

// URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll). Adding 0.0 turns -0 into 0 for printing.
Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return Eigen::Vector3d(std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))) +
         Eigen::Vector3d::Zero();
}

const char* typeName(const multibody::Joint& joint) {
  if (joint.type == multibody::JointType::Prismatic) return "prismatic";
  return joint.continuous ? "continuous" : "revolute";
}

ordered_json describe(const multibody::Model& model) {
  ordered_json joints = ordered_json::array();
  double movingMass = 0.0;
  for (const multibody::Joint& j : model.joints) {
    movingMass += j.body.mass;
    joints.push_back(
        {{"name", j.name},
         {"type", typeName(j)},
         {"parent", j.parent < 0
                        ? ordered_json(nullptr)
                        : ordered_json(model.joints[static_cast<std::size_t>(j.parent)].name)},
         {"parent_link", j.parentLink},
         {"child_link", j.childLink},
         {"origin",
          {{"xyz", vec(j.origin.translation())}, {"rpy", vec(rollPitchYaw(j.origin.linear()))}}},
         {"axis", vec(j.axis)},
         {"limits",
          {{"lower", bound(j.limits.lower)},
           {"upper", bound(j.limits.upper)},
           {"velocity", bound(j.limits.velocity)},
           {"effort", bound(j.limits.effort)}}},
         {"actuator",
          {{"rotor_inertia", j.actuator.rotorInertia}, {"gear_ratio", j.actuator.gearRatio}}},
         {"body",
          {{"mass", j.body.mass}, {"com", vec(j.body.com)}, {"inertia", mat(j.body.inertia)}}}});
  }
  ordered_json locked = ordered_json::object();
  for (const auto& [name, value] : model.locked) locked[name] = value;
  return {{"source", model.source},    {"root", model.rootLink},
          {"nq", model.nq()},          {"gravity", vec(model.gravity)},
          {"moving_mass", movingMass}, {"locked", locked},
          {"joints", joints}};
}

}  // namespace

void register_inspect(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<ModelArguments>();
  auto* cmd = app.add_subcommand("inspect", "Print the model built from a URDF as JSON");
  addModelArguments(*cmd, *args, true);
  cmd->footer(
      "Fixed and locked joints are merged into their parent bodies; body COM and inertia are "
      "in the joint's child link frame. Unbounded limits print as null.");
  cmd->callback([args, &ctx] {
    multibody::LoadOptions options = args->toLoadOptions();
    options.log = &ctx.log;
    std::cout << describe(multibody::loadUrdf(args->urdf, options)).dump(2) << "\n";
    ctx.exitStatus = 0;
  });
}

}  // namespace pemo::app
