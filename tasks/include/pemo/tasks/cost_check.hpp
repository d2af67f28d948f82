#pragma once

/// @file cost_check.hpp
/// A cost plugin's derivatives against central differences of its own values, at random
/// samples of a problem (`pemo plugins check`, `solver.derivatives: check`).

#include <string>
#include <vector>

#include "pemo/multibody/model.hpp"
#include "pemo/tasks/cost_plugin.hpp"
#include "pemo/tasks/task_spec.hpp"

namespace pemo::tasks {

struct CostCheckOptions {
  int samples = 20;         ///< random samples drawn
  unsigned seed = 1;        ///< of the samples
  double tolerance = 1e-4;  ///< worst relative error accepted per quantity
};

/// The worst relative error of one quantity's derivatives: "dL/dq" is the running cost's
/// gradient with respect to q, "dPhi/dtau" the terminal cost's, "d2L/dq dz" the rows of q in
/// the plugin's Hessian of L. Entry error |a - d| / max(|a|, |d|, floor), a the plugin's, d the
/// central difference, floor 1e-5 (1 + |value|) / max(1, |z|) for the differences' rounding.
struct QuantityCheck {
  std::string quantity;
  double worst = 0.0;  ///< worst relative error over entries and samples
  double t = 0.0;      ///< [s] time of the sample where it occurred
  int entry = 0;       ///< index within the quantity where it occurred
};

struct CostCheck {
  std::vector<QuantityCheck> quantities;  ///< in z order, running before terminal
  int samples = 0;
  double tolerance = 0.0;
  /// The quantity with the largest error above the tolerance, or null when all pass.
  const QuantityCheck* failure() const;
};

/// Checks `cost` at options.samples random samples of the problem of `model` and `spec`: t
/// uniform in [0, t_f] (t_f fixed or its initial guess), q uniform within the position limits
/// (start ± π where a limit is infinite), q̇ within ± the velocity limits, q̈ within ± 4 q̇_max /
/// t_f, τ, the wrenches and the link kinematics from the model there; the terminal cost at
/// t = t_f. Link quantities are perturbed one entry at a time like the others. The
/// plugin's Hessian is checked when it supplies one.
/// @throws pemo::PluginError when the plugin fails at a sample.
CostCheck checkCostDerivatives(const multibody::Model& model, const TaskSpec& spec,
                               CostInstance& cost, const CostCheckOptions& options = {});

/// A table: one line per quantity, its worst error and whether it passes.
std::string formatCostCheck(const CostCheck& check);

}  // namespace pemo::tasks
