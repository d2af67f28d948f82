#include "saved_solution.hpp"

#include <filesystem>
#include <limits>

#include "pemo/core/atomic_file.hpp"
#include "pemo/core/error.hpp"
#include "pemo/multibody/urdf.hpp"

namespace pemo::app {
namespace {

using nlohmann::json;

// summary.json writes infinite limits as null.
double numberOrInfinity(const json& v) {
  return v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>();
}

multibody::Model savedModel(const json& s) {
  multibody::LoadOptions options;
  options.activeJoints = s.at("joints").get<std::vector<std::string>>();
  for (const auto& [name, value] : s.at("locked").items())
    options.locked[name] = value.get<double>();
  const auto& g = s.at("gravity");
  options.gravity =
      Eigen::Vector3d(g.at(0).get<double>(), g.at(1).get<double>(), g.at(2).get<double>());
  for (const auto& [name, a] : s.at("actuators").items())
    options.actuators[name] = {a.at("rotor_inertia").get<double>(),
                               a.at("gear_ratio").get<double>()};
  return multibody::loadUrdf(s.at("urdf").get<std::string>(), options);
}

spline::JointTrajectory savedTrajectory(const json& s, const multibody::Model& model) {
  const auto& spline = s.at("spline");
  const auto knots = spline.at("knots").get<std::vector<double>>();
  const spline::BSplineBasis basis(s.at("degree").get<int>(),
                                   Eigen::Map<const Eigen::VectorXd>(knots.data(), knots.size()));
  Eigen::MatrixXd d(model.nq(), basis.numControlPoints());
  for (int j = 0; j < model.nq(); ++j) {
    const auto c = spline.at("coefficients").at(model.joints[j].name).get<std::vector<double>>();
    if (static_cast<int>(c.size()) != d.cols())
      throw InputError("spline.coefficients." + model.joints[j].name + " has " +
                       std::to_string(c.size()) + " values, the knots need " +
                       std::to_string(d.cols()));
    d.row(j) = Eigen::Map<const Eigen::RowVectorXd>(c.data(), d.cols());
  }
  return {basis, d, s.at("final_time").get<double>()};
}

}  // namespace

SavedSolution loadSavedSolution(const std::string& dir) {
  const std::string file = (std::filesystem::path(dir) / "summary.json").string();
  json summary;
  try {
    summary = json::parse(readTextFile(file));
  } catch (const json::exception& e) {
    throw InputError(file + ": not valid JSON (" + e.what() + ")");
  }
  try {
    multibody::Model model = savedModel(summary);
    spline::JointTrajectory trajectory = savedTrajectory(summary, model);
    const auto& torque = summary.at("limits").at("torque");
    Eigen::VectorXd effort(model.nq());
    for (int j = 0; j < model.nq(); ++j) effort[j] = numberOrInfinity(torque.at(j));
    return {file, std::move(summary), std::move(model), std::move(trajectory), effort};
  } catch (const json::exception& e) {
    throw InputError(file + ": " + e.what());
  } catch (const Error& e) {
    throw InputError(file + ": " + e.what());
  }
}

}  // namespace pemo::app
