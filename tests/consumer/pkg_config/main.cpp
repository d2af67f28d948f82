// Built with nothing but `pkg-config --cflags --libs pemo`: loads the installed example arm and
// evaluates its dynamics at rest.
#include <cmath>
#include <iostream>

#include <pemo/multibody/data.hpp>
#include <pemo/multibody/dynamics.hpp>
#include <pemo/multibody/urdf.hpp>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const auto model = pemo::multibody::loadUrdf(argv[1]);
  pemo::multibody::Data data(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nq());
  pemo::multibody::computeInverseDynamics(model, data, zero, zero, zero);
  // Hanging still, the torso carries the arm's weight: links of 1.5, 2.5 and 2 kg, g = 9.81.
  const double expected = 6.0 * 9.81;
  std::cout << model.nq() << " joints, f_z = " << data.wrench[0][2] << " N\n";
  if (model.nq() != 3 || !(std::abs(data.wrench[0][2] - expected) < 1e-9 * expected)) return 1;
  std::cout << "pkg-config consumer ok\n";
  return 0;
}
