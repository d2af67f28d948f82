#pragma once

// The objective of the point-to-point NLP: the plugin's running cost by quadrature over the
// uniform samples plus its terminal cost, times the objective scale. The link kinematics the
// plugin reads are computed here and its derivatives in them chained to (q, q̇, q̈).

#include <Eigen/Core>

#include "cost_links.hpp"
#include "nlp/sample_state.hpp"
#include "nlp/spline_variables.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/tasks/cost_plugin.hpp"

namespace pemo::tasks::detail {

/// J = Φ(t_f, final sample) + t_f Σ_k w_k L(sample k), trapezoid weights w on the uniform grid
/// only (refinement samples have weight 0: they constrain without changing J). A pass calls
/// begin(), then add() per sample while the dynamics Data holds that sample.
class CostTerm {
 public:
  /// All arguments outlive the term.
  CostTerm(const multibody::Model& model, const SplineVariables& variables, const TaskSpec& spec,
           CostInstance& cost);

  /// Starts a pass; a `gradient` pass also differentiates (the Data then holds derivatives).
  void begin(bool gradient);
  /// Sample k's terms (and their gradient in a gradient pass).
  void add(int k, const SampleState& state, const multibody::Data& data);
  /// Ends a pass: the scaled objective.
  double end();
  /// The scaled objective's gradient (size of x) at the last gradient pass.
  const Eigen::VectorXd& gradient() const { return grad_; }

  /// The NLP minimizes scale() * J (see PointToPointProblem::objectiveScale()).
  double scale() const { return scale_; }
  void setScale(double scale) { scale_ = scale; }
  /// Per sample (column), the scaled cost's gradient in its spline coordinates
  /// u_k = (q, t_f q̇, t_f² q̈ [, t_f]), at the last gradient pass.
  const Eigen::MatrixXd& elementGradients() const { return elementGradients_; }

  /// The plugin's cost and sample k's quadrature weight w_k (0: no running term there).
  CostInstance& cost() const { return cost_; }
  double weight(int k) const { return weights_[k]; }
  /// True when sample k carries the terminal term.
  bool terminalAt(int k) const { return k == variables_.numSamples() - 1 && cost_.hasTerminal(); }
  /// The plugin's sample k (t, q, q̇, q̈, τ, wrenches, links) from the state; with
  /// @p linkJacobian also linkJacobian() there.
  const CostSample& sampleAt(int k, const SampleState& state, bool linkJacobian = false);
  /// ∂(link entries)/∂(q, q̇, q̈) at the last sampleAt() that asked for it (CostLinks layout).
  const Eigen::MatrixXd& linkJacobian() const { return linkJacobian_; }
  CostLinks& links() { return links_; }

 private:
  void addGradient(int k, const SampleState& state, const multibody::Data& data);

  const SplineVariables& variables_;
  CostInstance& cost_;
  Eigen::VectorXd weights_;  ///< quadrature weight per sample
  double scale_ = 1.0;
  double value_ = 0.0;
  bool differentiate_ = false;
  Eigen::VectorXd grad_;
  CostSample sample_;
  CostGradient gradient_;
  CostLinks links_;
  Eigen::MatrixXd linkJacobian_;
  Eigen::VectorXd gq_, gqd_, gqdd_;
  Eigen::MatrixXd elementGradients_;
};

}  // namespace pemo::tasks::detail
