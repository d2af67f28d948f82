#pragma once
// Joint values in a problem file: {joint: value} for every joint, or a list in model order, and
// the check that they lie inside the limits.

#include <Eigen/Core>

#include "pemo/multibody/model.hpp"
#include "pemo/tasks/task_spec.hpp"
#include "yaml_view.hpp"

namespace pemo::tasks::detail {

/// Joint values given as {joint: value} (any order, all joints) or as a list in model order.
/// @throws InputError naming @p v.
Eigen::VectorXd jointVector(const YamlView& v, const multibody::Model& model);

/// Joint values given as {joint: value} for any subset of the joints, model order,
/// NaN for the joints not given. @throws InputError naming @p v.
Eigen::VectorXd someJoints(const YamlView& v, const multibody::Model& model);

/// @throws InputError naming @p where when a value of @p q lies outside @p limits.
void checkInside(const YamlView& where, const Eigen::VectorXd& q, const LimitSet& limits,
                 const multibody::Model& model);

}  // namespace pemo::tasks::detail
