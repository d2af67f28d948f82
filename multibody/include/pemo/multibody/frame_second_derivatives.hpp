#pragma once
/// @file frame_second_derivatives.hpp
/// Exact second derivatives of a frame's kinematics (frame_kinematics.hpp: pose, velocity and
/// acceleration of the frame origin) in y = (q, qd, qdd), contracted with a weight on those
/// quantities: what the Lagrangian Hessian of a cost or row on the frame needs.

#include <Eigen/Core>

#include <memory>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/multibody/frame_kinematics.hpp"
#include "pemo/multibody/model.hpp"

namespace pemo::multibody {

/// Weights of the frame quantities, in the units of (1 / that quantity) times those of the
/// contracted sum: position [1/m], rotation matrix entries (row a, column b), velocity
/// (1/(m/s), 1/(rad/s)) and acceleration (1/(m/s^2), 1/(rad/s^2)), as FrameKinematics holds
/// them. A zero weight leaves its quantity out.
struct FrameWeight {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Zero();
  Vector6d velocity = Vector6d::Zero();
  Vector6d acceleration = Vector6d::Zero();
};

/// Output and workspace of computeFrameSecondDerivatives() for one Model (N = model.nq()),
/// allocated once.
struct FrameSecondDerivatives {
  explicit FrameSecondDerivatives(const Model& model);
  ~FrameSecondDerivatives();
  FrameSecondDerivatives(FrameSecondDerivatives&&) noexcept;
  FrameSecondDerivatives& operator=(FrameSecondDerivatives&&) noexcept;

  /// 3N x 3N, symmetric, blocks over (q, qd, qdd): sum of weight . d^2(quantity)/dy dy.
  /// The (qd, qdd) and (qdd, qdd) blocks are zero (the kinematics are linear in qdd).
  Eigen::MatrixXd hessian;

  struct Workspace;  ///< forward-mode values along the frame's path (implementation detail)
  std::unique_ptr<Workspace> workspace;
};

/// The contracted second derivatives of the frame of @p kin at (q, @p qd, @p qdd): forward-mode
/// derivatives in q of the exact first derivatives, the (qd, qd) block in closed form. @p kin
/// must come from one of the functions of frame_kinematics.hpp for this frame at this q (it
/// reads path, screws and pose).
/// Allocates nothing. @throws pemo::InputError on a size mismatch.
void computeFrameSecondDerivatives(const Model& model, const FrameKinematics& kin,
                                   const Eigen::Ref<const Eigen::VectorXd>& qd,
                                   const Eigen::Ref<const Eigen::VectorXd>& qdd,
                                   const FrameWeight& weight, FrameSecondDerivatives& out);

}  // namespace pemo::multibody
