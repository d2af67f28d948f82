#pragma once

// The common part of the joint-limit rows at sample times (positions, velocities, torques):
// which samples and joints get a row, and the Jacobian entries of a row.

#include <vector>

#include "nlp/constraint_set.hpp"
#include "nlp/constraint_sets.hpp"
#include "pemo/tasks/refinement_row.hpp"
#include "pemo/tasks/task_spec.hpp"

namespace pemo::tasks::detail {

/// True when the spec samples this limit of this joint: its kind is switched on (and, for
/// positions, the joint has a finite limit).
bool specSamplesLimit(const TaskSpec& spec, LimitKind kind, int joint);

/// Rows of one limit kind, c = (quantity of joint i at sample k) / normalization_i: at every
/// uniform sample for every joint the spec samples, at a refinement sample only for the joints
/// asked for there. Per sample, joints in model order.
class SampledLimitRows : public ConstraintSet {
 public:
  /// Where a kind has rows: at every sample, or at the interior ones only (q and q̇ are fixed at
  /// both ends by the boundary map, so rows there would be constant).
  enum class At { AllSamples, InteriorSamples };
  /// What a row has Jacobian entries on: its joint's control points of the sample's span, or
  /// every joint's, and t_f (when it is free).
  enum class On { OwnJoint, OwnJointAndFinalTime, EveryJointAndFinalTime };
  /// What the rows of a kind bound: c = quantity / normalization per joint, within
  /// [lower, upper] per joint ([-1, 1] when empty).
  struct Limit {
    LimitKind kind;
    const Eigen::MatrixXd SampleState::*quantity;
    Eigen::VectorXd normalization;
    At at;
    On on;
    Eigen::VectorXd lower, upper;
  };

  void values(const SampleState& state, const Scatter& c) const final;
  Key key(int row) const override;
  bool samplesLimit(LimitKind kind, int joint) const override;
  bool constrains(double tau, LimitKind kind, int joint) const override;
  void addElementWeights(const Eigen::VectorXd& lambda, Eigen::Ref<Eigen::MatrixXd> sWeights,
                         Eigen::Ref<Eigen::MatrixXd> tauWeights) const final;

 protected:
  struct Row {
    int sample;
    int joint;
  };
  /// What a Jacobian entry differentiates by: control point first(sample) + r of `joint`, or
  /// t_f when r < 0.
  struct Column {
    int joint;
    int r;
  };

  SampledLimitRows(const ConstraintContext& context, Limit limit);

  const SplineVariables& variables_;
  const TaskSpec& spec_;
  std::vector<Row> rows_;
  std::vector<Column> columns_;  ///< parallel to structure()

 private:
  /// Entries of `row` on the free control points of `joint` in its sample's span.
  void addSplineEntries(int row, int joint);

  Limit limit_;
};

}  // namespace pemo::tasks::detail
