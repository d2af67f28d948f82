#pragma once

// What every piece of the point-to-point NLP reads: the trajectory at the samples and the
// inverse dynamics there, computed once per x by one pass.

#include <vector>

#include <Eigen/Core>

#include "nlp/spline_variables.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/model.hpp"

namespace pemo::tasks::detail {

/// The state at x of every sample k (columns): q, q̇ [/s], q̈ [/s²], τ [N m] and the wrenches
/// of the cost's joints, and after a derivative pass their derivatives in (q, q̇, q̈) per sample
/// (what the exact Hessian reads, so that it needs no dynamics pass of its own).
struct SampleState {
  double tf = 0.0;                       ///< [s]
  Eigen::MatrixXd D;                     ///< all control points, J x n
  Eigen::VectorXd viaTimes;              ///< normalized time of every via point (spec order)
  Eigen::MatrixXd q, qd, qdd;            ///< J x samples
  Eigen::MatrixXd tau;                   ///< J x samples
  std::vector<Eigen::MatrixXd> dtau;     ///< per sample J x 3J: [dτ/dq, dτ/dq̇, dτ/dq̈]
  Eigen::MatrixXd wrench;                ///< 6 per wrench joint x samples
  std::vector<Eigen::MatrixXd> dwrench;  ///< per sample 6 per wrench joint x 3J, as dtau
};

/// The dynamics pass: one inverse dynamics (with derivatives when asked) per sample, into a
/// SampleState. Between two calls of evaluate() the Data holds sample k's results (the cost
/// term reads its wrenches there).
class SampleDynamics {
 public:
  /// `wrenchJoints`: the joints whose wrench derivatives the cost needs.
  SampleDynamics(const multibody::Model& model, const SplineVariables& variables,
                 const std::vector<int>& wrenchJoints);

  /// Sets the state's D, t_f and via times from x; throws InputError when x has the wrong size.
  void begin(const Eigen::VectorXd& x, SampleState& state) const;
  /// Sample k into the state's column k, with dτ/d(q, q̇, q̈) when `derivatives`.
  const multibody::Data& evaluate(int k, bool derivatives, SampleState& state);
  /// A state sized for this problem; without `derivatives`, no dτ and wrench derivative blocks
  /// (J x 3J per sample), for a values-only pass.
  SampleState makeState(bool derivatives = true) const;
  /// The workspace, for what reads only its model constants.
  const multibody::Data& data() const { return data_; }

 private:
  const multibody::Model& model_;
  const SplineVariables& variables_;
  std::vector<int> wrenchJoints_;
  multibody::Data data_;
  Eigen::VectorXd q_, qd_, qdd_;
};

}  // namespace pemo::tasks::detail
