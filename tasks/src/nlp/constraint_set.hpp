#pragma once

// One kind of constraint rows of the point-to-point NLP (in the manner of ifopt's constraint
// sets): the rows, their bounds, the fixed sparse Jacobian block and its values, all from the
// shared SampleState. PointToPointProblem merges the sets' rows into one row order.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "nlp/sample_state.hpp"
#include "pemo/tasks/verification.hpp"

namespace pemo::tasks::detail {

/// Where a set writes its values in the problem's array: local index i goes to
/// data[position[i]]; no copy in between.
class Scatter {
 public:
  Scatter(Eigen::Ref<Eigen::VectorXd> data, const std::vector<int>& position)
      : data_(data.data()), position_(position.data()) {}
  double& operator[](std::size_t i) const { return data_[position_[i]]; }

 private:
  double* data_;
  const int* position_;
};

class ConstraintSet {
 public:
  /// One structural nonzero of the set's Jacobian block: local row, column of x.
  struct Entry {
    int row;
    int col;
  };
  /// What a row constrains, to match rows of two problems (multiplier warm start): the joint
  /// (or component) and where, a normalized time or an index among the set's points.
  struct Key {
    int joint;
    double where;
  };

  virtual ~ConstraintSet() = default;

  int numRows() const { return static_cast<int>(place_.size()); }
  /// The row order of the whole problem sorts rows by place, then by set, then by local row:
  /// rows at sample k have place k, rows not tied to a sample place numSamples().
  int place(int row) const { return place_[static_cast<std::size_t>(row)]; }
  double lower(int row) const { return lower_[static_cast<std::size_t>(row)]; }
  double upper(int row) const { return upper_[static_cast<std::size_t>(row)]; }
  /// Entries in local row order, each row's entries together.
  const std::vector<Entry>& structure() const { return structure_; }

  /// c of the local rows, c[row].
  virtual void values(const SampleState& state, const Scatter& c) const = 0;
  /// The Jacobian values, values[e] for structure()[e]; the state is a derivative pass's.
  virtual void jacobian(const SampleState& state, const Scatter& values) const = 0;
  virtual Key key(int row) const = 0;
  /// True when the set has rows for this limit of this joint at the sample times.
  virtual bool samplesLimit(LimitKind kind, int joint) const {
    (void)kind;
    (void)joint;
    return false;
  }
  /// True when the set has a row for this limit at this normalized time.
  virtual bool constrains(double tau, LimitKind kind, int joint) const {
    (void)tau;
    (void)kind;
    (void)joint;
    return false;
  }

  // The Hessian seam. A row whose curvature lives in one sample's spline coordinates
  // u_k = (q, t_f q̇, t_f² q̈ [, t_f]) belongs to element k (elementSample(row) = k) and gives
  // its gradient in u_k; an element-based Hessian sums the elements. A row linear in x has no
  // element (-1) and no curvature; any other row adds its own exact second derivatives.

  virtual int elementSample(int row) const {
    (void)row;
    return -1;
  }
  /// ∂c/∂u_k of every local row (column row of g, size(u) x numRows()); only the rows of an
  /// element are written, the others are left alone.
  virtual void elementGradients(const SampleState& state, Eigen::Ref<Eigen::MatrixXd> g) const {
    (void)state;
    (void)g;
  }
  /// For the exact Hessian: a row of an element is c = aᵀ (q, q̇, q̈) + bᵀ τ at its sample, with
  /// constant a and b; adds λ_r a_r to column k of `sWeights` (3J x samples) and λ_r b_r to
  /// column k of `tauWeights` (J x samples). `lambda` has one entry per local row.
  virtual void addElementWeights(const Eigen::VectorXd& lambda,
                                 Eigen::Ref<Eigen::MatrixXd> sWeights,
                                 Eigen::Ref<Eigen::MatrixXd> tauWeights) const {
    (void)lambda;
    (void)sWeights;
    (void)tauWeights;
  }
  /// Lower-triangle entries (row >= col, of x) that addSecondDerivatives() writes.
  const std::vector<Entry>& hessianEntries() const { return hessianEntries_; }
  /// Adds Σ λ_r ∂²c_r/∂x² of the rows without an element, values[e] for hessianEntries()[e].
  /// `lambda` has one entry per local row.
  virtual void addSecondDerivatives(const SampleState& state, const Eigen::VectorXd& lambda,
                                    const Scatter& values) const {
    (void)state;
    (void)lambda;
    (void)values;
  }

 protected:
  void addRow(int place, double lower, double upper) {
    place_.push_back(place);
    lower_.push_back(lower);
    upper_.push_back(upper);
  }
  void addEntry(int row, int col) { structure_.push_back({row, col}); }
  void addHessianEntry(int row, int col) { hessianEntries_.push_back({row, col}); }

 private:
  std::vector<int> place_;
  std::vector<double> lower_, upper_;
  std::vector<Entry> structure_;
  std::vector<Entry> hessianEntries_;
};

/// A set as part of the whole problem: where its local rows and Jacobian entries go.
struct PlacedSet {
  std::unique_ptr<ConstraintSet> set;
  std::vector<int> rows;     ///< problem row of each local row
  std::vector<int> entries;  ///< position in the problem's Jacobian structure of each entry
};

}  // namespace pemo::tasks::detail
