// Uses the installed headers and libraries as a user would: loads a URDF, evaluates its inverse
// dynamics and mass matrix at a given state, and compares them with the output of the in-tree
// `pemo dynamics` for the same state. Prints "consumer ok" when all of it agrees.
//
//   consumer URDF REFERENCE.json Q QD QDD      (Q etc. as `pemo dynamics`: joint=value,...)
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include <pemo/core/error.hpp>
#include <pemo/core/version.hpp>
#include <pemo/multibody/data.hpp>
#include <pemo/multibody/dynamics.hpp>
#include <pemo/multibody/urdf.hpp>
#include <pemo/solvers/registry.hpp>
#include <pemo/spline/bspline_basis.hpp>

namespace {

// Joint values of a "name=value,..." list; joints not named stay 0, as in `pemo dynamics`.
Eigen::VectorXd jointValues(const pemo::multibody::Model& model, const std::string& list) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nq());
  std::stringstream items(list);
  std::string item;
  while (std::getline(items, item, ',')) {
    const auto eq = item.find('=');
    const std::string name = item.substr(0, eq);
    const auto joint = std::find_if(model.joints.begin(), model.joints.end(),
                                    [&](const auto& j) { return j.name == name; });
    if (eq == std::string::npos || joint == model.joints.end()) {
      throw pemo::InputError("'" + item + "': not joint=value of a joint of the model");
    }
    v[joint - model.joints.begin()] = std::stod(item.substr(eq + 1));
  }
  return v;
}

// Largest |a - b| / (1 + |b|) seen; the libraries are the same, so only rounding may differ.
struct Difference {
  double worst = 0;
  std::string where;
  void add(double a, double b, const std::string& what) {
    const double d = std::abs(a - b) / (1 + std::abs(b));
    if (d > worst || std::isnan(d)) {  // a NaN stays the worst
      worst = d;
      where = what;
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::cerr << "usage: consumer URDF REFERENCE.json Q QD QDD\n";
    return 2;
  }
  try {
    const auto model = pemo::multibody::loadUrdf(argv[1]);
    pemo::multibody::Data data(model);
    const Eigen::VectorXd q = jointValues(model, argv[3]), qd = jointValues(model, argv[4]),
                          qdd = jointValues(model, argv[5]);
    pemo::multibody::computeInverseDynamics(model, data, q, qd, qdd);
    pemo::multibody::computeMassMatrix(model, data, q);

    std::ifstream in(argv[2]);
    const auto ref = nlohmann::json::parse(in);
    if (ref.at("joints").size() != static_cast<std::size_t>(model.nq())) {
      std::cerr << "the reference has " << ref.at("joints").size() << " joints, the model "
                << model.nq() << "\n";
      return 1;
    }
    Difference diff;
    for (int i = 0; i < model.nq(); ++i) {
      const std::string& name = model.joints[i].name;
      diff.add(data.tau[i], ref.at("tau").at(name).get<double>(), "tau." + name);
      for (int k = 0; k < 6; ++k) {
        diff.add(data.wrench[i][k], ref.at("wrench").at(name).at(k).get<double>(),
                 "wrench." + name + "[" + std::to_string(k) + "]");
      }
      for (int j = 0; j < model.nq(); ++j) {
        diff.add(data.massMatrix(i, j), ref.at("mass_matrix").at(i).at(j).get<double>(),
                 "mass_matrix[" + std::to_string(i) + "][" + std::to_string(j) + "]");
      }
    }
    // The other libraries answer too.
    const pemo::spline::BSplineBasis basis(4, 20);
    if (basis.numControlPoints() != 20 || pemo::solvers::solverNames().empty()) return 1;

    std::cout << "pemo " << PEMO_VERSION_STRING << ", " << argv[1] << ": " << model.nq()
              << " joints, largest relative difference to the in-tree result " << diff.worst
              << (diff.where.empty() ? "" : " (" + diff.where + ")") << "\n";
    if (!(diff.worst <= 1e-12)) return 1;
    std::cout << "consumer ok\n";
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
