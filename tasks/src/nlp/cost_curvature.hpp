#pragma once

// Second derivatives of a cost plugin's L (or Φ) with respect to its sample quantities
// z = (t, q, q̇, q̈, τ, wrenches, links), for the exact Lagrangian Hessian: the plugin's own when it
// supplies them (the optional running_hessian / terminal_hessian of cost_abi.h), otherwise
// central differences of its exact gradient in z (a few dozen cheap plugin calls per sample,
// no dynamics; exact to rounding for costs at most quadratic in z).

#include <Eigen/Core>

#include "pemo/tasks/cost_plugin.hpp"

namespace pemo::tasks::detail {

class CostCurvature {
 public:
  /// `cost` outlives this object.
  explicit CostCurvature(CostInstance& cost);

  /// Size of z: 1 + 4 nq + 6 (wrench joints) + 24 (links).
  int size() const { return size_; }
  /// z's layout: offsets of t (0), q, q̇, q̈, τ, the wrench columns and the link columns
  /// (column-major), and their sizes.
  int offsetQ() const { return 1; }
  int offsetTau() const { return 1 + 3 * nq_; }
  int offsetWrench() const { return 1 + 4 * nq_; }
  int wrenchSize() const { return wrenchSize_; }
  int offsetLink() const { return offsetWrench() + wrenchSize_; }
  int linkSize() const { return size_ - offsetLink(); }

  /// ∂ℓ/∂z into `gradient` and ∂²ℓ/∂z² into `hessian` (symmetrized) at `sample`, ℓ = L
  /// (`running`) or Φ. Allocates nothing.
  void evaluate(bool running, const CostSample& sample, Eigen::VectorXd& gradient,
                Eigen::MatrixXd& hessian);

 private:
  void read(const CostGradient& gradient, Eigen::Ref<Eigen::VectorXd> out) const;
  void call(bool running, const CostSample& sample);

  CostInstance& cost_;
  int nq_ = 0;
  int size_ = 0;
  int wrenchSize_ = 0;
  CostSample shifted_;
  CostGradient gradient_;
  Eigen::VectorXd plus_, minus_;
};

}  // namespace pemo::tasks::detail
