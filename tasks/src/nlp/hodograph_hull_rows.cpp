// The hodograph hulls: every control point h·d_i / t_f^r of the r-th hodograph of q_i (q̇, q̈
// or the jerk) within [-L_i, L_i], which bounds that derivative for every t (convex hull), not
// only at the samples. Linear in the control points; t_f makes it curved, and these rows add
// their exact second derivatives to an element-based Hessian.

#include <cmath>

#include "nlp/constraint_sets.hpp"
#include "pemo/spline/hodograph.hpp"

namespace pemo::tasks::detail {
namespace {

using HodographMap = Eigen::SparseMatrix<double, Eigen::RowMajor>;

class HodographHullRows final : public ConstraintSet {
 public:
  /// Rows for the joints with a finite entry in @p limit (none when @p limit is empty).
  HodographHullRows(const ConstraintContext& c, int order, const Eigen::VectorXd& limit)
      : variables_(c.variables), order_(order), limit_(limit) {
    if (limit.size() == 0 || !limit.array().isFinite().any()) return;
    hodograph_ = spline::derivativeControlPoints(c.variables.basis(), order).map;
    const auto& boundary = variables_.boundary();
    const int tfIndex = variables_.finalTimeIndex();
    for (int i = 0; i < variables_.numJoints(); ++i)
      for (int m = 0; m < hodograph_.rows(); ++m) {
        if (!std::isfinite(limit[i])) continue;
        bool free = false;
        for (HodographMap::InnerIterator it(hodograph_, m); it; ++it)
          free = free || boundary.freeIndex(i, static_cast<int>(it.col())) >= 0;
        if (!free) continue;
        const int row = numRows();
        rows_.push_back({m, i});
        addRow(variables_.numSamples(), -1.0, 1.0);
        for (HodographMap::InnerIterator it(hodograph_, m); it; ++it) {
          const int col = boundary.freeIndex(i, static_cast<int>(it.col()));
          if (col < 0) continue;
          addEntry(row, col);
          points_.push_back(static_cast<int>(it.col()));
        }
        if (tfIndex >= 0) {
          addEntry(row, tfIndex);
          points_.push_back(-1);
        }
      }
    // Second derivatives only couple t_f with the variables: entry v is (t_f, v).
    if (tfIndex >= 0 && numRows() > 0)
      for (int v = 0; v < variables_.size(); ++v) addHessianEntry(tfIndex, v);
  }

  void values(const SampleState& state, const Scatter& c) const override {
    for (int row = 0; row < numRows(); ++row) {
      const Row& w = rows_[static_cast<std::size_t>(row)];
      c[static_cast<std::size_t>(row)] = hodograph_.row(w.point).dot(state.D.row(w.joint)) /
                                         (timeScale(state.tf) * limit_[w.joint]);
    }
  }

  void jacobian(const SampleState& state, const Scatter& values) const override {
    const double tf = state.tf;
    for (std::size_t e = 0; e < points_.size(); ++e) {
      const Row& w = rows_[static_cast<std::size_t>(structure()[e].row)];
      const double scale = 1.0 / (timeScale(tf) * limit_[w.joint]);
      const int point = points_[e];
      values[e] = point < 0
                      ? -order_ * hodograph_.row(w.point).dot(state.D.row(w.joint)) * scale / tf
                      : hodograph_.coeff(w.point, point) * scale;
    }
  }

  Key key(int row) const override {
    const Row& w = rows_[static_cast<std::size_t>(row)];
    return {w.joint, static_cast<double>(w.point)};
  }

  // With c = h·d_i / (t_f^r L): ∂²c/∂d∂t_f = -r h / (t_f^(r+1) L), ∂²c/∂t_f² = r (r+1) c / t_f².
  void addSecondDerivatives(const SampleState& state, const Eigen::VectorXd& lambda,
                            const Scatter& values) const override {
    if (hessianEntries().empty()) return;
    const double tf = state.tf;
    const auto& boundary = variables_.boundary();
    const auto tfTf = static_cast<std::size_t>(variables_.finalTimeIndex());  // (t_f, t_f)
    for (int row = 0; row < numRows(); ++row) {
      const Row& w = rows_[static_cast<std::size_t>(row)];
      if (lambda[row] == 0.0) continue;
      const double scale = lambda[row] * order_ / (timeScale(tf) * tf * limit_[w.joint]);
      double hd = 0.0;
      for (HodographMap::InnerIterator it(hodograph_, w.point); it; ++it) {
        const int cp = static_cast<int>(it.col());
        hd += it.value() * state.D(w.joint, cp);
        const int col = boundary.freeIndex(w.joint, cp);
        if (col >= 0) values[static_cast<std::size_t>(col)] -= scale * it.value();
      }
      values[tfTf] += (order_ + 1) * scale * hd / tf;
    }
  }

 private:
  struct Row {
    int point;  ///< hodograph control point
    int joint;
  };
  double timeScale(double tf) const { return std::pow(tf, order_); }

  const SplineVariables& variables_;
  int order_;
  const Eigen::VectorXd& limit_;
  HodographMap hodograph_;  ///< derivative control points = map * d (times 1 / t_f^order)
  std::vector<Row> rows_;
  std::vector<int> points_;  ///< per entry: control point of the column, -1 for t_f
};

}  // namespace

std::unique_ptr<ConstraintSet> makeVelocityHullRows(const ConstraintContext& context) {
  static const Eigen::VectorXd none;
  return std::make_unique<HodographHullRows>(
      context, 1, context.spec.constraints.velocityHull ? context.spec.limits.velocity : none);
}

std::unique_ptr<ConstraintSet> makeAccelerationHullRows(const ConstraintContext& context) {
  return std::make_unique<HodographHullRows>(context, 2, context.spec.limits.acceleration);
}

std::unique_ptr<ConstraintSet> makeJerkHullRows(const ConstraintContext& context) {
  return std::make_unique<HodographHullRows>(context, 3, context.spec.limits.jerk);
}

}  // namespace pemo::tasks::detail
