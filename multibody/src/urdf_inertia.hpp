#pragma once
// Rigid-body merging and physical-validity checks of inertias, used by the URDF loader.

#include <Eigen/Core>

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

/// Whether @p inertia [kg m^2] (about the COM) can be the inertia of a real mass distribution.
/// Semi-definite inertias (massless helper links, point masses) pass unless
/// @p requireDefinite. The triangle inequality on principal moments uses a tolerance relative
/// to the trace, because exported URDFs round their values.
InertiaCheck checkInertia(const Eigen::Matrix3d& inertia, bool requireDefinite);

}  // namespace pemo::multibody::detail
