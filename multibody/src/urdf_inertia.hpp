#pragma once
// Rigid-body merging and physical-validity checks of inertias, used by the URDF loader.

#include <Eigen/Core>

#include <cmath>
#include <string>

#include "pemo/multibody/model.hpp"

namespace pemo::multibody::detail {

/// Sums rigidly joined bodies in one frame. Keeps mass, first moment and the inertia about the
/// frame origin, which add without reference to the (still unknown) common COM.
class RigidBodySum {
 public:
  /// Adds a body of @p mass [kg] with COM @p com [m] and inertia @p inertiaAboutCom [kg m^2],
  /// both resolved in this sum's frame.
  void add(double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertiaAboutCom);
  double mass() const { return mass_; }
  /// |trace| of the inertia about the frame origin [kg m^2]: the size of the terms that
  /// body() subtracts, so the scale of its rounding (a point mass off the origin comes out
  /// with principal moments of ~1e-19 instead of 0).
  double roundingScale() const { return std::abs(inertiaAboutOrigin_.trace()); }
  /// Combined body: total mass, common COM, inertia about that COM (parallel-axis theorem).
  /// A massless sum keeps its COM at the origin.
  Body body() const;

 private:
  double mass_ = 0.0;
  Eigen::Vector3d firstMoment_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertiaAboutOrigin_ = Eigen::Matrix3d::Zero();
};

/// Outcome of checking an inertia; `text` says why it failed ("" when valid).
struct InertiaCheck {
  enum class Verdict { Valid, NotPositive, BreaksTriangle } verdict = Verdict::Valid;
  std::string text;
};

/// Whether @p inertia [kg m^2] (about the COM) can be the inertia of a real mass distribution:
/// positive semi-definite (a point mass has none) with principal moments satisfying the
/// triangle inequality, both with a tolerance relative to the trace, because exported URDFs
/// round their values; @p scale [kg m^2], if larger than the trace, sets that tolerance instead
/// (RigidBodySum::roundingScale() for a merged body).
InertiaCheck checkInertia(const Eigen::Matrix3d& inertia, double scale = 0.0);

/// Throws ModelError naming a joint when the joint-space mass matrix of @p model (rotors
/// included) is singular at a generic configuration within the limits: nothing with mass or
/// inertia moves about that joint's axis (point masses on it, no rotor), so no torque
/// determines its acceleration.
void checkMassMatrix(const Model& model);

}  // namespace pemo::multibody::detail
