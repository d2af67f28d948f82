#pragma once
/// @file frame_kinematics.hpp
/// Kinematics of a frame fixed to a body (a link, a tool frame, a point): pose, velocity,
/// acceleration, frame Jacobian and their exact derivatives with respect to q and qd.
/// Vectors are (linear, angular), resolved in the root frame, linear ones at the frame's
/// origin (Pinocchio's LOCAL_WORLD_ALIGNED, KDL's hybrid Jacobian).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/model.hpp"

namespace pemo::multibody {

/// Outputs and workspace of the frame algorithms for one Model (N = model.nq()), allocated
/// once; valid after the function that documents them has run.
struct FrameKinematics {
  explicit FrameKinematics(const Model& model);

  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< frame in the root frame [m]
  Vector6d velocity = Vector6d::Zero();  ///< (v [m/s] of the origin, omega [rad/s])
  /// (a [m/s^2], the origin's classical acceleration, angular acceleration [rad/s^2]).
  Vector6d acceleration = Vector6d::Zero();
  /// 6 x N: d velocity / d qd = d acceleration / d qdd; zero columns off the root-body path.
  Matrix6Xd jacobian;
  Matrix6Xd dvelocity_dq;       ///< 6 x N: d velocity / d q (= d acceleration / d qd - dJ/dt)
  Matrix6Xd dacceleration_dq;   ///< 6 x N
  Matrix6Xd dacceleration_dqd;  ///< 6 x N: dJ/dt + d velocity / d q

  // ---- workspace (implementation detail) ------------------------------------------------
  std::vector<int> path;  ///< joints from the root down to the frame's body
  /// Per joint (columns), (linear at the root origin, angular), root frame: its unit screw,
  /// and the spatial velocity and acceleration of its child body.
  Matrix6Xd screw, bodyVelocity, bodyAcceleration;
};

/// Pose and Jacobian of @p frame at @p q; also updates data.framePose and
/// data.jointFramePose of the joints on the frame's path.
/// @throws pemo::InputError on a size mismatch or a body index outside the model.
void computeFrameJacobian(const Model& model, Data& data, const BodyFrame& frame,
                          const Eigen::Ref<const Eigen::VectorXd>& q, FrameKinematics& out);

/// computeFrameJacobian() plus the frame's velocity and acceleration at (q, qd, qdd).
void computeFrameKinematics(const Model& model, Data& data, const BodyFrame& frame,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& qd,
                            const Eigen::Ref<const Eigen::VectorXd>& qdd, FrameKinematics& out);

/// computeFrameKinematics() plus dvelocity_dq, dacceleration_dq and dacceleration_dqd.
void computeFrameKinematicsDerivatives(const Model& model, Data& data, const BodyFrame& frame,
                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                                       const Eigen::Ref<const Eigen::VectorXd>& qdd,
                                       FrameKinematics& out);

/// Second derivative of the frame origin's position p(q), contracted with @p weight (3,
/// root frame): H = sum_i weight_i d^2 p_i / dq dq (N x N, symmetric), for the Lagrangian
/// Hessian of rows on p. Reads the screws of the last call of one of the functions above
/// for this frame. @throws pemo::InputError on a size mismatch.
void computeFramePositionHessian(const Model& model, const FrameKinematics& kin,
                                 const Eigen::Vector3d& weight, Eigen::Ref<Eigen::MatrixXd> H);

}  // namespace pemo::multibody
