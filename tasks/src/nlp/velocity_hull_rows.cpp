// The velocity hull: every control point h·d_i / t_f of the hodograph q̇_i within
// [-q̇_max,i, q̇_max,i], which bounds q̇_i for every t (convex hull), not only at the samples.
// Linear in the control points; t_f makes it curved, and these rows add their exact second
// derivatives to an element-based Hessian.

#include "nlp/constraint_sets.hpp"
#include "pemo/spline/hodograph.hpp"

namespace pemo::tasks::detail {
namespace {

using HodographMap = Eigen::SparseMatrix<double, Eigen::RowMajor>;

class VelocityHullRows final : public ConstraintSet {
 public:
  explicit VelocityHullRows(const ConstraintContext& c)
      : variables_(c.variables),
        velocity_(c.spec.limits.velocity),
        hodograph_(spline::derivativeControlPoints(c.variables.basis(), 1).map) {
    if (!c.spec.constraints.velocityHull) return;
    const auto& boundary = variables_.boundary();
    const int tfIndex = variables_.finalTimeIndex();
    for (int i = 0; i < variables_.numJoints(); ++i)
      for (int m = 0; m < hodograph_.rows(); ++m) {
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
      c[static_cast<std::size_t>(row)] =
          hodograph_.row(w.point).dot(state.D.row(w.joint)) / (state.tf * velocity_[w.joint]);
    }
  }

  void jacobian(const SampleState& state, const Scatter& values) const override {
    const double tf = state.tf;
    for (std::size_t e = 0; e < points_.size(); ++e) {
      const Row& w = rows_[static_cast<std::size_t>(structure()[e].row)];
      const double scale = 1.0 / (tf * velocity_[w.joint]);
      const int point = points_[e];
      values[e] = point < 0 ? -hodograph_.row(w.point).dot(state.D.row(w.joint)) * scale / tf
                            : hodograph_.coeff(w.point, point) * scale;
    }
  }

  Key key(int row) const override {
    const Row& w = rows_[static_cast<std::size_t>(row)];
    return {w.joint, static_cast<double>(w.point)};
  }

  // With c = h·d_i: ∂²/∂d∂t_f = -h / (t_f² q̇_max) and ∂²/∂t_f² = 2c / (t_f³ q̇_max).
  void addSecondDerivatives(const SampleState& state, const Eigen::VectorXd& lambda,
                            const Scatter& values) const override {
    if (hessianEntries().empty()) return;
    const double tf = state.tf;
    const auto& boundary = variables_.boundary();
    const auto tfTf = static_cast<std::size_t>(variables_.finalTimeIndex());  // (t_f, t_f)
    for (int row = 0; row < numRows(); ++row) {
      const Row& w = rows_[static_cast<std::size_t>(row)];
      if (lambda[row] == 0.0) continue;
      const double scale = lambda[row] / (tf * tf * velocity_[w.joint]);
      double c = 0.0;
      for (HodographMap::InnerIterator it(hodograph_, w.point); it; ++it) {
        const int cp = static_cast<int>(it.col());
        c += it.value() * state.D(w.joint, cp);
        const int col = boundary.freeIndex(w.joint, cp);
        if (col >= 0) values[static_cast<std::size_t>(col)] -= scale * it.value();
      }
      values[tfTf] += 2.0 * scale * c / tf;
    }
  }

 private:
  struct Row {
    int point;  ///< hodograph control point
    int joint;
  };
  const SplineVariables& variables_;
  const Eigen::VectorXd& velocity_;
  HodographMap hodograph_;  ///< q̇ control points = map * d (times 1 / t_f)
  std::vector<Row> rows_;
  std::vector<int> points_;  ///< per entry: control point of the column, -1 for t_f
};

}  // namespace

std::unique_ptr<ConstraintSet> makeVelocityHullRows(const ConstraintContext& context) {
  return std::make_unique<VelocityHullRows>(context);
}

}  // namespace pemo::tasks::detail
