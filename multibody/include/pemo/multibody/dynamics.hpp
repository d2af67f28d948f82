#pragma once
/// @file dynamics.hpp
/// Inverse dynamics by the Projection Equation in subsystem form (paper eqs. (4)-(6), (15)).
/// All functions take q [rad | m], qd [rad/s | m/s], qdd [rad/s^2 | m/s^2], each of size N,
/// and throw pemo::InputError on a size mismatch.

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/model.hpp"

namespace pemo::multibody {

/// Joint forces only (fastest path): fills data.tau.
void computeTorques(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& qd,
                    const Eigen::Ref<const Eigen::VectorXd>& qdd);

/// Joint forces and the reaction wrench of every joint: fills data.tau, data.wrench, data.Qc.
void computeInverseDynamics(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& qd,
                            const Eigen::Ref<const Eigen::VectorXd>& qdd);

/// Mass matrix M(q) = sum_n F_n^T M_n F_n (symmetric, rotors included): fills data.massMatrix.
void computeMassMatrix(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// Nonlinear terms g(q, qd) = tau(q, qd, 0), gravity included: fills data.nonlinear.
void computeNonlinearTerms(const Model& model, Data& data,
                           const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& qd);

/// Subsystem mass matrix M_n (7 x 7) in the describing velocities (v0, wF, qd_n) of joint n,
/// resolved in its subsystem frame; constant, rotor included.
Matrix7d subsystemMassMatrix(const Model& model, int joint);

}  // namespace pemo::multibody
