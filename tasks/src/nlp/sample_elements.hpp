#pragma once

// The geometry every element-based Hessian of the point-to-point NLP shares. Element k is the
// part of the Lagrangian that depends on sample k's spline coordinates
// u_k = (q, t_f q̇, t_f² q̈ [, t_f]): the running cost there and the rows with elementSample k.
// u_k is linear in the span's free control points (and t_f), u_k = A_k x_local, so an element
// matrix B_k (≈ or = ∇²_u of the element) adds A_kᵀ B_k A_k to the Hessian.

#include <vector>

#include <Eigen/Core>

#include "nlp/constraint_set.hpp"
#include "nlp/sample_state.hpp"
#include "nlp/spline_variables.hpp"
#include "pemo/solvers/nlp_problem.hpp"

namespace pemo::tasks::detail {

class SampleElements {
 public:
  /// The Hessian structure: every span's local block and every set's hessianEntries().
  SampleElements(const SplineVariables& variables, const std::vector<PlacedSet>& sets);

  /// Size of u_k: 3J, plus 1 when t_f is free.
  int size() const { return size_; }
  /// Lower triangle, sorted by (row, col).
  const std::vector<solvers::SparseEntry>& structure() const { return structure_; }
  /// Positions in structure() of set s's hessianEntries().
  const std::vector<int>& setPositions(std::size_t s) const { return setPositions_[s]; }
  /// u_k of every sample k into column k of `u` (size() x samples).
  void coordinates(const SampleState& state, Eigen::MatrixXd& u) const;
  /// values += A_kᵀ B A_k for element k (B size() square, symmetric), lower triangle.
  void add(int k, const Eigen::MatrixXd& B, Eigen::Ref<Eigen::VectorXd> values);

 private:
  /// A local variable of a span: control point first + r of `joint`, or t_f when r < 0.
  struct Local {
    int joint;
    int r;
  };
  /// The nonzeros of one column of A_k: one per derivative order of its joint (one for t_f).
  struct Tap {
    int row[3];
    double value[3];
    int count;
  };

  const SplineVariables& variables_;
  int size_ = 0;
  /// per span (a knot span is the set of samples with the same first control point)
  std::vector<std::vector<Local>> spanLocals_;
  std::vector<std::vector<int>> spanPositions_;  ///< L x L, position in structure_
  std::vector<std::vector<int>> setPositions_;
  std::vector<solvers::SparseEntry> structure_;
  std::vector<Tap> taps_;  ///< per local variable of the span being assembled
  Eigen::MatrixXd localBA_;
};

}  // namespace pemo::tasks::detail
