#include <Eigen/Core>
#include <optional>
#include <ostream>
#include <string>

#include "fuzz_entry.hpp"
#include "pemo/core/error.hpp"
#include "pemo/core/log.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/dynamics.hpp"
#include "pemo/multibody/urdf.hpp"

namespace pemo::fuzz {

Outcome fuzzUrdfOnce(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  // Warnings go through the loader's log path too, but nowhere: a stream without a buffer.
  std::ostream sink(nullptr);
  Log log(Verbosity::Normal, sink);
  multibody::LoadOptions options;
  options.log = &log;
  // Admits more bodies to the dynamics (positive definiteness is still required), e.g. romeo.
  options.requirePhysicalInertia = false;
  std::optional<multibody::Model> model;
  try {
    model = multibody::loadUrdfString(xml, "fuzz.urdf", options);
  } catch (const Error&) {
    return Outcome::Rejected;
  }
  // A state away from zero so that every term of the recursion (gravity, Coriolis, inertia)
  // is non-zero; joint limits do not matter to the dynamics.
  const int n = model->nq();
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(n, 0.3, -0.4);
  const Eigen::VectorXd qd = Eigen::VectorXd::Constant(n, 0.5);
  const Eigen::VectorXd qdd = Eigen::VectorXd::Constant(n, -0.7);
  multibody::Data work(*model);
  multibody::computeInverseDynamics(*model, work, q, qd, qdd);
  return Outcome::Accepted;
}

}  // namespace pemo::fuzz
