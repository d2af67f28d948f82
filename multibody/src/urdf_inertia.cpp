#include "urdf_inertia.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "pemo/core/error.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/dynamics.hpp"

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

InertiaCheck checkInertia(const Eigen::Matrix3d& inertia, double scale) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(inertia, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d p = eigen.eigenvalues();  // ascending
  const double slack = kRelativeTolerance * std::max(std::abs(inertia.trace()), scale);
  if (p(0) < -slack) {
    return {InertiaCheck::Verdict::NotPositive,
            "inertia is not positive semi-definite (principal moments " + number(p(0)) + ", " +
                number(p(1)) + ", " + number(p(2)) + ")"};
  }
  if (p(0) + p(1) < p(2) - slack) {
    return {InertiaCheck::Verdict::BreaksTriangle,
            "inertia violates the triangle inequality (principal moments " + number(p(0)) + " + " +
                number(p(1)) + " < " + number(p(2)) + ")"};
  }
  return {};
}

void checkMassMatrix(const Model& model) {
  const int n = model.nq();
  // A configuration no special geometry singles out (a point mass can sit on an axis at q = 0
  // only), inside the limits: the golden-ratio sequence of fractions of each range.
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) {
    const double fraction = 0.3 + 0.4 * std::fmod(0.618034 * (i + 1), 1.0);
    const JointLimits& l = model.joints[static_cast<std::size_t>(i)].limits;
    q[i] = std::isfinite(l.lower) && std::isfinite(l.upper)
               ? l.lower + fraction * (l.upper - l.lower)
               : fraction;
  }
  Data data(model);
  computeMassMatrix(model, data, q);
  const Eigen::MatrixXd& M = data.massMatrix;
  // Scaled to a unit diagonal, so revolute (kg m^2) and prismatic (kg) joints compare.
  const Eigen::VectorXd diagonal = M.diagonal();
  int singular = -1;
  double smallest = 0.0;
  for (int i = 0; i < n && singular < 0; ++i)
    if (!(diagonal[i] > 0.0)) singular = i;
  if (singular < 0) {
    const Eigen::VectorXd d = diagonal.cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd scaled = d.asDiagonal() * M * d.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(scaled);
    smallest = eigen.eigenvalues()[0];
    // Rounding leaves ~1e-16 where a direction has no inertia; real arms stay above 1e-8.
    if (smallest > 1e-10) return;
    eigen.eigenvectors().col(0).cwiseAbs().maxCoeff(&singular);
  }
  const Joint& joint = model.joints[static_cast<std::size_t>(singular)];
  throw ModelError(model.source + ": joint " + inQuotes(joint.name) +
                   ": the joint-space mass matrix is singular (smallest eigenvalue " +
                   number(smallest) + " of the unit-diagonal M): nothing with mass or inertia " +
                   "moves about its axis, and it has no rotor; give a link on it rotational " +
                   "inertia or a <transmission> rotor inertia");
}

}  // namespace pemo::multibody::detail
