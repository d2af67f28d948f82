#pragma once
/// @file kinematics.hpp
/// Forward kinematics of the subsystem frames.

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/model.hpp"

namespace pemo::multibody {

/// Fills data.framePose (child link frame of every joint in the root frame) for positions
/// @p q (N, [rad | m]). @throws pemo::InputError on a size mismatch.
void computeForwardKinematics(const Model& model, Data& data,
                              const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace pemo::multibody
