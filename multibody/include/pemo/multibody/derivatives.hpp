#pragma once
/// @file derivatives.hpp
/// Exact first derivatives of the joint forces and of reaction wrenches (analytic recursion).

#include <Eigen/Core>

#include <vector>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/model.hpp"

namespace pemo::multibody {

/// Fills data.tau, data.wrench, data.Qc, data.dtau_dq, data.dtau_dqd, data.dtau_dqdd (= M) and,
/// for every joint in @p wrenchJoints (in that order), data.dwrench_dq/dqd/dqdd (6 x N, the
/// derivatives of data.wrench[k]). Allocation-free when @p wrenchJoints equals the list given
/// to Data::requestWrenchDerivatives() (or to the previous call).
/// @throws pemo::InputError on a size mismatch or a joint index out of range.
void computeInverseDynamicsDerivatives(const Model& model, Data& data,
                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                                       const Eigen::Ref<const Eigen::VectorXd>& qdd,
                                       const std::vector<int>& wrenchJoints);

}  // namespace pemo::multibody
