// Uses the installed headers and libraries as a user would: loads the installed example arm,
// evaluates its dynamics and a spline, and prints "consumer ok" when all of it worked.
#include <iostream>
#include <string>

#include <pemo/core/error.hpp>
#include <pemo/core/version.hpp>
#include <pemo/multibody/data.hpp>
#include <pemo/multibody/dynamics.hpp>
#include <pemo/multibody/urdf.hpp>
#include <pemo/solvers/registry.hpp>
#include <pemo/spline/bspline_basis.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer PREFIX\n";
    return 2;
  }
  try {
    const std::string urdf =
        std::string(argv[1]) + "/share/pemo/examples/humanoid_arm/humanoid_arm.urdf";
    const auto model = pemo::multibody::loadUrdf(urdf);
    pemo::multibody::Data data(model);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nq());
    pemo::multibody::computeInverseDynamics(model, data, zero, zero, zero);
    // Hanging still, the torso carries the arm's weight.
    if (!(data.wrench[0][2] > 50.0)) return 1;
    const pemo::spline::BSplineBasis basis(4, 20);
    if (basis.numControlPoints() != 20) return 1;
    if (pemo::solvers::solverNames().empty()) return 1;
    std::cout << "pemo " << PEMO_VERSION_STRING << ": " << model.nq()
              << " joints, f_z = " << data.wrench[0][2] << " N\nconsumer ok\n";
  } catch (const pemo::Error& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
