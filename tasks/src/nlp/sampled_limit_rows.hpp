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
  void values(const SampleState& state, Eigen::Ref<Eigen::VectorXd> c) const final;
  Key key(int row) const override;
  bool samplesLimit(LimitKind kind, int joint) const override;
  bool constrains(double tau, LimitKind kind, int joint) const override;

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

  /// What the rows of a kind bound. `interiorOnly`: no rows at the first and last sample (q and
  /// q̇ are fixed there by the boundary map, so those rows would be constant). `normalization`,
  /// `lower` and `upper` per joint; no bounds means [-1, 1].
  struct Limit {
    LimitKind kind;
    bool interiorOnly;
    const Eigen::MatrixXd SampleState::*quantity;
    Eigen::VectorXd normalization;
    Eigen::VectorXd lower, upper;
  };
  SampledLimitRows(const ConstraintContext& context, Limit limit);

  /// Entries of `row` on the free control points of `joint` in its sample's span.
  void addSplineEntries(int row, int joint);
  /// The entry of `row` on t_f, when t_f is free.
  void addFinalTimeEntry(int row);

  const SplineVariables& variables_;
  const TaskSpec& spec_;
  std::vector<Row> rows_;
  std::vector<Column> columns_;  ///< parallel to structure()

 private:
  Limit limit_;
};

}  // namespace pemo::tasks::detail
