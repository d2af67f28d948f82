// `pemo dynamics URDF --q ... --qd ... --qdd ...`: joint forces, joint wrenches and the mass
// matrix at one state, as JSON (DESIGN.md command-line contract), for checks by other tools.

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "model_arguments.hpp"
#include "pemo/core/error.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/dynamics.hpp"
#include "pemo/multibody/urdf.hpp"

namespace pemo::app {
namespace {

using nlohmann::ordered_json;

struct DynamicsArgs {
  ModelArguments model;
  std::string q, qd, qdd;
};

// Joints left out are 0; naming a held or unknown joint is an input error, not a silent no-op.
Eigen::VectorXd stateVector(const multibody::Model& model, const std::string& text,
                            const std::string& option) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nq());
  for (const auto& [name, value] : parseJointValues(text, option)) {
    if (model.locked.count(name) != 0) {
      throw InputError(model.source + ": " + option + ": joint '" + name +
                       "' is locked; its value comes from --lock");
    }
    v(model.jointIndex(name)) = value;
  }
  return v;
}

void runDynamics(const DynamicsArgs& args, Context& ctx) {
  multibody::LoadOptions options = args.model.toLoadOptions();
  options.log = &ctx.log;
  const multibody::Model model = multibody::loadUrdf(args.model.urdf, options);
  const Eigen::VectorXd q = stateVector(model, args.q, "--q");
  const Eigen::VectorXd qd = stateVector(model, args.qd, "--qd");
  const Eigen::VectorXd qdd = stateVector(model, args.qdd, "--qdd");

  multibody::Data data(model);
  multibody::computeInverseDynamics(model, data, q, qd, qdd);
  multibody::computeMassMatrix(model, data, q);

  ordered_json names = ordered_json::array();
  ordered_json tau = ordered_json::object();
  ordered_json wrench = ordered_json::object();
  ordered_json mass = ordered_json::array();
  for (int i = 0; i < model.nq(); ++i) {
    const std::string& name = model.joints[static_cast<std::size_t>(i)].name;
    names.push_back(name);
    tau[name] = data.tau(i);
    const auto& w = data.wrench[static_cast<std::size_t>(i)];
    wrench[name] = {w(0), w(1), w(2), w(3), w(4), w(5)};
    ordered_json row = ordered_json::array();
    for (int k = 0; k < model.nq(); ++k) row.push_back(data.massMatrix(i, k));
    mass.push_back(row);
  }
  const ordered_json out = {
      {"joints", names}, {"tau", tau}, {"wrench", wrench}, {"mass_matrix", mass}};
  std::cout << out.dump(2) << "\n";
  ctx.exitStatus = 0;
}

}  // namespace

void register_dynamics(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<DynamicsArgs>();
  auto* cmd = app.add_subcommand(
      "dynamics", "Joint forces, joint wrenches and mass matrix at one state, as JSON");
  addModelArguments(*cmd, args->model, false);
  cmd->add_option("--q", args->q, "Joint positions [rad | m]; missing joints are 0")
      ->type_name("J=V,...");
  cmd->add_option("--qd", args->qd, "Joint velocities [rad/s | m/s]")->type_name("J=V,...");
  cmd->add_option("--qdd", args->qdd, "Joint accelerations [rad/s^2 | m/s^2]")
      ->type_name("J=V,...");
  cmd->footer(
      "wrench.J = (fx, fy, fz, mx, my, mz): what J's parent exerts on the subtree below J, moment "
      "about J's origin, in J's frame before it moves.");
  cmd->callback([args, &ctx] { runDynamics(*args, ctx); });
}

}  // namespace pemo::app
