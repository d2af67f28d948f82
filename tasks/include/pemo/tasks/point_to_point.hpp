#pragma once

/// @file point_to_point.hpp
/// The paper's point-to-point problem (eqs. (7)-(17)) as a nonlinear program: B-spline control
/// points (and t_f) as variables, boundary conditions through the spline map, joint position,
/// velocity and torque limits at sample times, a plugin cost integrated over the samples.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/multibody/model.hpp"
#include "pemo/solvers/nlp_problem.hpp"
#include "pemo/spline/joint_trajectory.hpp"
#include "pemo/tasks/cost_plugin.hpp"
#include "pemo/tasks/refinement_row.hpp"
#include "pemo/tasks/task_spec.hpp"
#include "pemo/tasks/verification.hpp"

namespace pemo::tasks {

namespace detail {
class SplineVariables;
struct SampleState;
class SampleDynamics;
class CostTerm;
struct PlacedSet;
class HessianStrategy;
}  // namespace detail

/// Variables x = (free control points, joint-major; t_f when free; the normalized times of the via
/// points without a given time, in the spec's order). Constraint rows, per
/// uniform sample τ_k of spec.trajectory.samples: q_i (positions, interior samples, finite limits
/// only), q̇_i / q̇_max,i (interior samples), τ_i / τ_max,i (all samples), each when the spec
/// samples that kind; at the refinement times only the rows asked for; then the velocity
/// hodograph rows when asked. Cost
/// J = Φ(t_f, final sample) + t_f Σ_k w_k L(sample k), trapezoid weights w on the uniform grid
/// only, so refinement samples constrain without changing J. Every derivative is exact.
class PointToPointProblem final : public solvers::NlpProblem {
 public:
  /// `model`, `spec` and `cost` must outlive the problem. `x0` (numVariables()) starts the
  /// solve; use initialVariables() for the paper's guess.
  PointToPointProblem(const multibody::Model& model, const TaskSpec& spec, CostInstance& cost,
                      const std::vector<RefinementRow>& refinement = {});
  ~PointToPointProblem() override;
  PointToPointProblem(const PointToPointProblem&) = delete;
  PointToPointProblem& operator=(const PointToPointProblem&) = delete;

  int numVariables() const override;
  int numConstraints() const override { return static_cast<int>(cLower_.size()); }
  Eigen::VectorXd variableLower() const override;
  Eigen::VectorXd variableUpper() const override;
  Eigen::VectorXd constraintLower() const override { return cLower_; }
  Eigen::VectorXd constraintUpper() const override { return cUpper_; }
  Eigen::VectorXd initialGuess() const override { return x0_; }
  std::vector<solvers::SparseEntry> jacobianStructure() const override { return structure_; }
  void evalValues(const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) override;
  void evalDerivatives(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> grad,
                       Eigen::Ref<Eigen::VectorXd> jacValues) override;

  /// Lagrangian Hessian for backends that take one (Ipopt). spec.hessian Exact (the default):
  /// the exact objFactor ∇²f + Σ λ_j ∇²c_j, per sample from the cost's second derivatives in its
  /// sample quantities, the dynamics' second derivatives and the spline map with its t_f
  /// scalings (nlp/exact_hessian.hpp), same structure as below. PartitionedSr1:
  /// a partitioned quasi-Newton approximation. Every sample k is one element, a
  /// function of its spline coordinates u_k = (q, t_f q̇, t_f² q̈ [, t_f]), which are linear in x;
  /// its element gathers the running cost and the torque and velocity rows of that sample. An
  /// element matrix B_k (3J or 3J + 1 square, SR1) learns from the change of the element's
  /// gradient between successive evalHessian() points, at the multipliers of the later call,
  /// and H = Σ_k A_kᵀ B_k A_k. The velocity hull rows, linear but for 1 / t_f, add their exact
  /// second derivatives. The first call has no curvature yet and returns those exact terms only.
  bool hasHessian() const override;
  std::vector<solvers::SparseEntry> hessianStructure() const override;
  void evalHessian(const Eigen::VectorXd& x, double objFactor, const Eigen::VectorXd& lambda,
                   Eigen::Ref<Eigen::VectorXd> values) override;
  /// Element updates applied and skipped so far, summed over elements and calls.
  struct HessianUpdates {
    int applied = 0;
    int skipped = 0;
  };
  const HessianUpdates& hessianUpdates() const { return hessianUpdates_; }

  /// Replaces the starting point (size numVariables()).
  void setInitialGuess(const Eigen::VectorXd& x0);
  /// The paper's initial guess (interpolated start, supports, goal; perturbed if the spec
  /// says so) as variables.
  Eigen::VectorXd initialVariables() const;
  /// The trajectory that variables `x` describe.
  spline::JointTrajectory trajectory(const Eigen::VectorXd& x) const;
  /// Variables of a trajectory on the same basis (the boundary entries are ignored; free via
  /// times at their initial guess).
  Eigen::VectorXd variables(const spline::JointTrajectory& trajectory) const;
  /// Normalized time of every via point (spec order) at `x`: the given ones, and the free ones
  /// from x. @throws pemo::InputError when x has the wrong size.
  Eigen::VectorXd viaTimes(const Eigen::VectorXd& x) const;
  /// Sample times (normalized) of the constraints, sorted.
  const Eigen::VectorXd& sampleTaus() const;
  /// True when the spec samples this limit of this joint (its rows exist at sample times).
  bool samplesLimit(LimitKind kind, int joint) const;
  /// True when the problem has a row for this limit at this sample time.
  bool constrains(double tau, LimitKind kind, int joint) const;
  /// Multipliers for this problem's rows from `lambda` (size previous.numConstraints()), the
  /// multipliers of `previous`, a problem of the same model and spec with fewer refinement rows:
  /// a row that `previous` has too (the same kind and joint at the same sample time, or the same
  /// hull point) keeps its multiplier, a new row gets 0. Rows are matched by what they constrain,
  /// not by position: refinement samples sort in between the uniform ones, so every row after
  /// the first new sample moves. Both problems minimize the same scaled objective (the scale
  /// depends on the uniform samples only), so the multipliers need no rescaling.
  /// @throws pemo::InputError when lambda has the wrong size.
  Eigen::VectorXd multipliersFrom(const PointToPointProblem& previous,
                                  const Eigen::VectorXd& lambda) const;
  /// The NLP minimizes objectiveScale() * J, with the scale 1 / max(1, |J(x0)|) at the paper's
  /// initial guess: a cost of thousands (N^2 s) then weighs like the normalized constraints,
  /// while small costs, whose optimum may be far larger than their start, are left alone.
  /// J = NLP objective / objectiveScale(). The scale is 1 when the cost cannot be evaluated at
  /// the guess (a pemo::Error), which the solve then reports.
  double objectiveScale() const;
  /// Wall time spent in evalValues / evalDerivatives so far [s].
  double evaluationTime() const { return evaluationTime_; }

 private:
  /// evalValues without timing, for callers that are timed themselves.
  void computeValues(const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c);
  /// Puts the constraint sets' rows into one order and their Jacobian blocks into one structure.
  void placeRows();
  void finiteDifferenceDerivatives(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> grad,
                                   Eigen::Ref<Eigen::VectorXd> jacValues);
  void exactDerivatives(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> grad,
                        Eigen::Ref<Eigen::VectorXd> jacValues);

  const TaskSpec& spec_;
  // The pieces (tasks/src/nlp/): the variables, the per-sample state one dynamics pass fills,
  // the cost, one set per constraint kind, and the Hessian strategy (none when the backend
  // makes its own).
  std::unique_ptr<detail::SplineVariables> variables_;
  std::unique_ptr<detail::SampleState> state_;
  std::unique_ptr<detail::SampleDynamics> dynamics_;
  std::unique_ptr<detail::CostTerm> cost_;
  std::vector<detail::PlacedSet> sets_;
  std::unique_ptr<detail::HessianStrategy> hessian_;
  Eigen::VectorXd cLower_, cUpper_, x0_;
  std::vector<solvers::SparseEntry> structure_;
  Eigen::VectorXd fdPlus_, fdMinus_, hessianGrad_, hessianJac_;
  /// exactDerivatives() ran at derivativeX_ and nothing has overwritten its per-sample state
  Eigen::VectorXd derivativeX_;
  bool derivativesCurrent_ = false;
  HessianUpdates hessianUpdates_;
  double evaluationTime_ = 0.0;
};

}  // namespace pemo::tasks
