#include "urdf_inertia.hpp"

#include <Eigen/Eigenvalues>

#include "urdf_text.hpp"

namespace pemo::multibody::detail {
namespace {

// Inertia of a point mass at r about the origin: m (|r|^2 E - r r^T).
Eigen::Matrix3d pointInertia(double mass, const Eigen::Vector3d& r) {
  return mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
}

// Relative slack for rounding in exported files: a few digits are typical, so 1e-6 of the trace
// accepts honest rounding while still rejecting inertias that are physically impossible.
constexpr double kRelativeTolerance = 1e-6;

}  // namespace

void RigidBodySum::add(double mass, const Eigen::Vector3d& com,
                       const Eigen::Matrix3d& inertiaAboutCom) {
  mass_ += mass;
  firstMoment_ += mass * com;
  inertiaAboutOrigin_ += inertiaAboutCom + pointInertia(mass, com);
}

Body RigidBodySum::body() const {
  Body body;
  body.mass = mass_;
  if (mass_ > 0.0) body.com = firstMoment_ / mass_;
  body.inertia = inertiaAboutOrigin_ - pointInertia(mass_, body.com);
  // Restore exact symmetry lost to rounding in the subtraction above.
  body.inertia = 0.5 * (body.inertia + body.inertia.transpose()).eval();
  return body;
}

InertiaCheck checkInertia(const Eigen::Matrix3d& inertia, bool requireDefinite) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(inertia, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d p = eigen.eigenvalues();  // ascending
  const double slack = kRelativeTolerance * std::abs(inertia.trace());
  if (p(0) < -slack || (requireDefinite && p(0) <= 0.0)) {
    return {InertiaCheck::Verdict::NotPositive,
            std::string("inertia is not positive ") +
                (requireDefinite ? "definite" : "semi-definite") + " (principal moments " +
                number(p(0)) + ", " + number(p(1)) + ", " + number(p(2)) + ")"};
  }
  if (p(0) + p(1) < p(2) - slack) {
    return {InertiaCheck::Verdict::BreaksTriangle,
            "inertia violates the triangle inequality (principal moments " + number(p(0)) + " + " +
                number(p(1)) + " < " + number(p(2)) + ")"};
  }
  return {};
}

}  // namespace pemo::multibody::detail
