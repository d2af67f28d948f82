/// @file
/// Link kinematics in a cost's sample (part of the SDK, cost_sdk.hpp): what a cost asks for
/// and the named parts of what it gets.
#ifndef PEMO_TASKS_COST_SDK_LINKS_HPP
#define PEMO_TASKS_COST_SDK_LINKS_HPP

#include <Eigen/Core>
#include <string>
#include <type_traits>

#include "pemo/tasks/cost_abi.h"

namespace pemo::sdk {

/// A point on a link whose kinematics every sample carries: the link frame moved by @p offset
/// (in the link frame). @p key names the parameter the link came from, so that pemo reports an
/// unknown link at `cost.parameters.<key>` with its line.
struct LinkRequest {
  std::string name;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< [m], link frame
  std::string key;
};

/// The named parts of link request k's column of `links` (PEMO_COST_LINK_SIZE x n, the layout
/// of cost_abi.h) in a sample, its gradient or an automatic-derivative sample, all in the root
/// frame and of the requested point: position [m], rotation of the link frame, velocity
/// [m/s], angular velocity [rad/s], acceleration [m/s^2], angular acceleration [rad/s^2].
/// In a Gradient the same names are the derivatives' places, writable.
template <class Derived>
class LinkParts {
 public:
  auto linkPosition(int k) const { return part(k, PEMO_COST_LINK_POSITION); }
  auto linkPosition(int k) { return part(k, PEMO_COST_LINK_POSITION); }
  auto linkVelocity(int k) const { return part(k, PEMO_COST_LINK_VELOCITY); }
  auto linkVelocity(int k) { return part(k, PEMO_COST_LINK_VELOCITY); }
  auto linkAngularVelocity(int k) const { return part(k, PEMO_COST_LINK_ANGULAR_VELOCITY); }
  auto linkAngularVelocity(int k) { return part(k, PEMO_COST_LINK_ANGULAR_VELOCITY); }
  auto linkAcceleration(int k) const { return part(k, PEMO_COST_LINK_ACCELERATION); }
  auto linkAcceleration(int k) { return part(k, PEMO_COST_LINK_ACCELERATION); }
  auto linkAngularAcceleration(int k) const { return part(k, PEMO_COST_LINK_ANGULAR_ACCELERATION); }
  auto linkAngularAcceleration(int k) { return part(k, PEMO_COST_LINK_ANGULAR_ACCELERATION); }
  /// The 3 x 3 rotation (stored row by row).
  auto linkRotation(int k) const {
    using Scalar = typename std::decay_t<decltype(self().links)>::Scalar;
    return Eigen::Map<const Eigen::Matrix<Scalar, 3, 3, Eigen::RowMajor>>(
        self().links.col(k).data() + PEMO_COST_LINK_ROTATION);
  }
  auto linkRotation(int k) {
    using Scalar = typename std::decay_t<decltype(self().links)>::Scalar;
    return Eigen::Map<Eigen::Matrix<Scalar, 3, 3, Eigen::RowMajor>>(self().links.col(k).data() +
                                                                    PEMO_COST_LINK_ROTATION);
  }

 private:
  const Derived& self() const { return static_cast<const Derived&>(*this); }
  Derived& self() { return static_cast<Derived&>(*this); }
  auto part(int k, int at) const { return self().links.col(k).template segment<3>(at); }
  auto part(int k, int at) { return self().links.col(k).template segment<3>(at); }
};

}  // namespace pemo::sdk

#endif  // PEMO_TASKS_COST_SDK_LINKS_HPP
