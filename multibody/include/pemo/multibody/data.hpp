#pragma once
/// @file data.hpp
/// Workspace of the multibody algorithms: every buffer an evaluation writes is allocated here,
/// once, from the Model, so evaluations in the optimizer's hot loop never touch the heap.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/multibody/fixed_rotation.hpp"
#include "pemo/multibody/kernel_path.hpp"
#include "pemo/multibody/model.hpp"

namespace pemo::multibody {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Vector7d = Eigen::Matrix<double, 7, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix7d = Eigen::Matrix<double, 7, 7>;
using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Matrix7Xd = Eigen::Matrix<double, 7, Eigen::Dynamic>;

/// Preallocated inputs/outputs of the algorithms for one Model (N = model.nq()).
/// Outputs are valid after the function that documents them has run.
struct Data {
  /// Allocates every buffer for @p model and caches per-body constants derived from it.
  /// @throws pemo::InputError if a joint's parent does not precede it or an axis is not unit.
  explicit Data(const Model& model);

  /// Preallocates the wrench-derivative blocks for @p joints (indices into Model::joints);
  /// computeInverseDynamicsDerivatives() with the same list then does not allocate.
  void requestWrenchDerivatives(const std::vector<int>& joints);

  // ---- outputs -------------------------------------------------------------------------
  Eigen::VectorXd tau;  ///< joint forces [N m | N], N
  /// W_J per joint: (fx, fy, fz [N], mx, my, mz [N m]) that the parent exerts on the subtree,
  /// moment about J's origin, resolved in J's frame before its motion (URDF origin frame).
  std::vector<Vector6d> wrench;
  std::vector<Vector7d> Qc;                  ///< _nQ^c of eq. (5): (W_J, tau_J)
  Eigen::MatrixXd massMatrix;                ///< M(q) [kg m^2 | kg | kg m], N x N
  Eigen::VectorXd nonlinear;                 ///< g(q, qd) of eq. (15), gravity included, N
  std::vector<Eigen::Isometry3d> framePose;  ///< subsystem (child link) frames in the root frame
  Eigen::MatrixXd dtau_dq, dtau_dqd, dtau_dqdd;  ///< N x N; dtau_dqdd = M
  std::vector<int> wrenchJoints;  ///< joints whose wrench derivatives are filled, in this order
  std::vector<Matrix6Xd> dwrench_dq, dwrench_dqd, dwrench_dqdd;  ///< per wrenchJoints, 6 x N

  /// Code path of the dynamics recursion; defaultKernelPath() at construction. Both paths
  /// give the same results to rounding; set it to compare them.
  KernelPath kernel = KernelPath::Portable;

  // ---- workspace (implementation detail; layout may change) -----------------------------
  /// Per-subsystem state of the projection-equation recursion. The recursion works in the
  /// subsystem frame turned so that the joint axis is its z axis (an "axis frame"): the joint
  /// motion is then a plain rotation about z or a shift along z.
  struct Subsystem {
    Eigen::Matrix3d Rnp;  ///< rotation parent frame -> this frame (mass matrix pass)
    Eigen::Vector3d rpn;  ///< this frame's origin in the parent frame [m] (mass matrix pass)
    double c = 1, s = 0;  ///< cos q, sin q of a revolute joint
    // 3-vectors of the recursion, axis frame, padded to 4 lanes (the last one 0) so that
    // the AVX2 path moves each in one register: origin in the parent's axis frame [m],
    // angular velocity, absolute acceleration of the origin, angular acceleration, and the
    // accumulated _nQ^c (force, moment about the origin).
    alignas(32) double r[4]{}, w[4]{}, a[4]{}, dw[4]{}, f[4]{}, m[4]{};
    double tau = 0;  ///< accumulated joint force of _nQ^c
  };
  std::vector<Subsystem> sub;
  /// Per-joint constants of the recursion in one record per joint (one joint's step reads
  /// one contiguous block). A: axis frame (z -> joint axis, in the subsystem frame).
  struct JointConstants {
    FixedRotation axisFrame;            ///< A
    FixedRotation originRotation;       ///< C = A_parent^T R_origin A
    Eigen::Vector3d originOffset;       ///< A_parent^T t_origin [m]
    Eigen::Vector3d mc;                 ///< first moment m c, axis frame [kg m]
    Eigen::Matrix3d inertiaOrigin;      ///< body inertia about the origin, axis frame [kg m^2]
    double mass = 0;                    ///< [kg]
    double rotorInertia = 0, gear = 1;  ///< actuator J_r [kg m^2] and i [-]
    int parent = -1;
    bool revolute = true, parentRevolute = true;
    /// Revolute joint whose origin is the parent's (a spherical wrist): no lever arm terms.
    bool atParentOrigin = false;
    /// C, C^T, A and the inertia as columns, and the offset and m c, padded to 4 lanes
    /// (x, y, z, 0) for the AVX2 path. The derivative pass, which works in the root frame,
    /// reads the URDF origin (rotation columns, translation), the joint axis, the body's
    /// inertia about its centre of mass and the centre of mass, all in the subsystem frame,
    /// in the same form.
    struct alignas(32) Lanes {
      double C[3][4], Ct[3][4], A[3][4], inertia[3][4], offset[4], mc[4];
      double originR[3][4], originT[4], axis[4], inertiaCom[3][4], com[4];
    } lanes{};
  };
  std::vector<JointConstants> recursion;
  std::vector<Matrix7Xd> Fn;  ///< dy_n/dqd (7 x N) for the mass matrix
  std::vector<Matrix7d> Mn;   ///< subsystem mass matrices (constant)
  Matrix7Xd MnFn;             ///< M_n F_n scratch

  /// Node of the world-frame derivative pass: one per joint, its body subtree plus, in the
  /// projections, the joint's own rotor (which hangs on the parent body). Every 3-vector is
  /// padded to 4 lanes (the last one 0) like Subsystem's; a spatial 6-vector is a pair
  /// (linear, angular) of them.
  struct Node {
    int parent = -1;  ///< parent node (= parent joint), -1 = root
    // Child link pose after the motion (rotation columns, origin), and the joint frame
    // before it: rows of its rotation and its origin.
    alignas(32) double R[3][4]{}, t[4]{}, frameRows[3][4]{}, frameOrigin[4]{};
    // Motion subspace, velocity, acceleration (world, at origin), parent-motion terms.
    alignas(32) double S[2][4]{}, v[2][4]{}, a[2][4]{}, cv[2][4]{}, ca[2][4]{};
    // Composite spatial inertia of the body subtree as mass, first moment h and rotational
    // inertia theta about the origin (columns), and its velocity-product matrix B as the
    // vector beta of its off-diagonal blocks and its angular block B22 (columns).
    double mass = 0;
    alignas(32) double h[4]{}, theta[3][4]{}, beta[4]{}, b22[3][4]{};
    // Composite momentum and force of the body subtree, and the projections used by the
    // pair terms (Y is also dF/dqdd of the node's coordinate).
    alignas(32) double Hc[2][4]{}, F[2][4]{}, Y[2][4]{}, Z[2][4]{}, Dq[2][4]{}, Dv[2][4]{};
  };
  std::vector<Node> nodes;
  /// Rotor of a joint in the derivative pass (world frame, padded like Node); unused where
  /// J_r = 0.
  struct RotorState {
    alignas(32) double axis[4]{};    ///< world axis a
    alignas(32) double u[4]{};       ///< w_parent x a [1/s]
    alignas(32) double moment[4]{};  ///< its force: a pure moment [N m]
    double spin = 0;                 ///< axial angular momentum [kg m^2/s]
  };
  std::vector<RotorState> rotors;
  std::vector<char> ancestorOrSelf;               ///< N x N: [m * N + n] = joint m is n or above n
  std::vector<Eigen::Isometry3d> jointFramePose;  ///< joint frames before motion, in the root
};

}  // namespace pemo::multibody
