#pragma once

// The partitioned quasi-Newton Hessian (see PointToPointProblem::evalHessian). Ipopt's
// limited-memory BFGS stalls on smooth costs like the joint load: a handful of pairs cannot
// hold the curvature of a hundred samples (docs/benchmarks.md has the counts). A sample's
// Lagrangian terms depend on only 3J spline coordinates (and t_f), so one small matrix per sample
// learns its curvature from few steps.

#include <vector>

#include <Eigen/Core>

#include "nlp/constraint_set.hpp"
#include "nlp/cost_term.hpp"
#include "nlp/hessian_strategy.hpp"
#include "nlp/sample_elements.hpp"
#include "pemo/solvers/sr1_matrix.hpp"
#include "pemo/tasks/point_to_point.hpp"

namespace pemo::tasks::detail {

/// One SR1 matrix per sample element; it learns from the change of the element's gradient
/// between successive evaluate() points, at the multipliers of the later call. The sets' rows
/// without an element add their exact second derivatives.
class PartitionedSr1 final : public HessianStrategy {
 public:
  /// All arguments outlive the strategy; `updates` counts the element updates.
  PartitionedSr1(const SplineVariables& variables, const SampleState& state, const CostTerm& cost,
                 const std::vector<PlacedSet>& sets, PointToPointProblem::HessianUpdates& updates);

  const std::vector<solvers::SparseEntry>& structure() const override {
    return elements_.structure();
  }
  void evaluate(const Eigen::VectorXd& x, double objFactor, const Eigen::VectorXd& lambda,
                Eigen::Ref<Eigen::VectorXd> values) override;

 private:
  /// u_k and the element gradients at the current pass.
  void gather();
  void update(const Eigen::VectorXd& x, double objFactor, const Eigen::VectorXd& lambda);

  const SampleState& state_;
  const CostTerm& cost_;
  const std::vector<PlacedSet>& sets_;
  PointToPointProblem::HessianUpdates& updates_;
  SampleElements elements_;
  std::vector<solvers::Sr1Matrix> matrices_;  ///< per sample
  /// at the current and the previous point: u per sample, cost gradient per sample, and per
  /// set the rows' gradients in u (columns)
  Eigen::MatrixXd coords_, prevCoords_, costBasis_, prevCostBasis_;
  std::vector<Eigen::MatrixXd> rowBasis_, prevRowBasis_;
  std::vector<Eigen::VectorXd> setLambda_;  ///< per set, its rows' multipliers
  Eigen::MatrixXd gNew_, gOld_;
  Eigen::VectorXd prevX_;
  bool started_ = false;
};

}  // namespace pemo::tasks::detail
