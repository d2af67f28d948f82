#pragma once

// The exact Lagrangian Hessian of the point-to-point NLP (see PointToPointProblem::evalHessian).
// Element k is a function Ψ_k(y) of the sample quantities y = (q, q̇, q̈, t_f): the running cost
// t_f w_k L and the terminal cost Φ there, through τ(y) and the wrenches W(y), and the rows at
// sample k (linear in q̇ and τ). Its exact Hessian in y comes from the plugin's second
// derivatives in its sample quantities (CostCurvature), the chain rule through dτ and dW, and
// the multibody second derivatives Σ w_i ∇²τ_i + Σ μ ∇²W with the weights of the cost and the
// rows, and for link kinematics ζ(y) the plugin reads, ∂ζ/∂y and Σ g ∇²ζ (CostLinks). y = (q, v /
// t_f, a / t_f², t_f) in the spline coordinates u_k = (q, v, a [, t_f]), so B_k = Mᵀ ∇²Ψ M plus the
// curvature of that map times ∂Ψ/∂q̇ and ∂Ψ/∂q̈, and H = Σ A_kᵀ B_k A_k.

#include <vector>

#include <Eigen/Core>

#include "nlp/constraint_set.hpp"
#include "nlp/cost_curvature.hpp"
#include "nlp/cost_term.hpp"
#include "nlp/hessian_strategy.hpp"
#include "nlp/sample_elements.hpp"
#include "nlp/sample_state.hpp"
#include "pemo/multibody/second_derivatives.hpp"

namespace pemo::tasks::detail {

class ExactHessian final : public HessianStrategy {
 public:
  /// All arguments outlive the strategy.
  ExactHessian(const multibody::Model& model, const SplineVariables& variables,
               const SampleDynamics& dynamics, SampleState& state, CostTerm& cost,
               const std::vector<PlacedSet>& sets);

  const std::vector<solvers::SparseEntry>& structure() const override {
    return elements_.structure();
  }
  void evaluate(const Eigen::VectorXd& x, double objFactor, const Eigen::VectorXd& lambda,
                Eigen::Ref<Eigen::VectorXd> values) override;

 private:
  /// ∇²Ψ_k into hy_ and ∂Ψ_k/∂y into gy_ (the rows' part comes in through the weights).
  void sampleHessian(int k, double objFactor);
  /// Adds c (f ∇²ℓ + ∇f ∇ℓᵀ + ∇ℓ ∇fᵀ) of one cost term c f(t_f) ℓ(t(t_f), y) at sample k.
  void addCostTerm(int k, bool running, double c);
  /// B_k from ∇²Ψ and ∂Ψ/∂y: the map to u_k.
  void toSplineCoordinates(int k);

  const multibody::Model& model_;
  const SplineVariables& variables_;
  const SampleDynamics& dynamics_;
  SampleState& state_;
  CostTerm& cost_;
  const std::vector<PlacedSet>& sets_;
  SampleElements elements_;
  CostCurvature curvature_;
  multibody::SecondDerivativesData second_;
  std::vector<Eigen::VectorXd> setLambda_;    ///< per set, its rows' multipliers
  Eigen::MatrixXd sWeights_, tauWeights_;     ///< the rows' weights per sample (columns)
  Eigen::VectorXd tauWeight_, wrenchWeight_;  ///< the contraction weights of one sample
  Eigen::VectorXd linkWeight_;                ///< of the link kinematics' curvature
  Eigen::VectorXd gz_, gl_, gy_;
  Eigen::VectorXd d_, c_, hc_;  ///< ∂y/∂u: its diagonal, its t_f column; ∇²Ψ c
  Eigen::MatrixXd hz_, pz_, hl_, hy_, hm_, b_;
};

}  // namespace pemo::tasks::detail
