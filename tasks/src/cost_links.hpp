#pragma once

// The link kinematics a cost plugin asks for (CostInstance::links()), from the model's frame
// kinematics: their values in a sample, their exact Jacobian in y = (q, q̇, q̈) for the chain
// rule of the cost's gradient, and for the exact Lagrangian Hessian the kinematics' curvature
// contracted with the cost's gradient, Σ_r g_r ∇²ζ_r(y), exact (frame_second_derivatives.hpp).

#include <vector>

#include <Eigen/Core>

#include "pemo/multibody/data.hpp"
#include "pemo/multibody/frame_kinematics.hpp"
#include "pemo/multibody/frame_second_derivatives.hpp"
#include "pemo/multibody/model.hpp"
#include "pemo/tasks/cost_plugin.hpp"

namespace pemo::tasks::detail {

class CostLinks {
 public:
  /// The requests of @p cost on @p model (which outlives this object); every link name must be
  /// the model's (CostInstance::create checked it).
  CostLinks(const multibody::Model& model, const CostInstance& cost);

  /// Number of link requests (columns of CostSample::link).
  int size() const { return static_cast<int>(frames_.size()); }
  bool empty() const { return frames_.empty(); }

  /// The link columns of a sample at (q, q̇, q̈). Allocates nothing.
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& q,
                const Eigen::Ref<const Eigen::VectorXd>& qd,
                const Eigen::Ref<const Eigen::VectorXd>& qdd, LinkMatrix& out);
  /// evaluate() and ∂ζ/∂y into @p jacobian (24 · size() rows in LinkMatrix's storage order,
  /// 3 nq columns (q, q̇, q̈)). Allocates nothing.
  void differentiate(const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd,
                     const Eigen::Ref<const Eigen::VectorXd>& qdd, LinkMatrix& out,
                     Eigen::Ref<Eigen::MatrixXd> jacobian);
  /// Σ_r weight_r ∂²ζ_r/∂y² (3 nq square, symmetric) added to @p hessian, weight = ∂ℓ/∂ζ in
  /// the layout of ζ. Allocates nothing.
  void addCurvature(const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& qd,
                    const Eigen::Ref<const Eigen::VectorXd>& qdd,
                    const Eigen::Ref<const Eigen::VectorXd>& weight,
                    Eigen::Ref<Eigen::MatrixXd> hessian);

 private:
  // Link k's 24 values from the kinematics of the last call (and with @p block its 24 x 3 nq
  // Jacobian).
  void store(int k, LinkMatrix& out) const;
  void storeJacobian(Eigen::Ref<Eigen::MatrixXd> block) const;

  const multibody::Model& model_;
  std::vector<multibody::BodyFrame> frames_;
  multibody::Data data_;
  multibody::FrameKinematics kin_;
  multibody::FrameSecondDerivatives second_;
};

}  // namespace pemo::tasks::detail
