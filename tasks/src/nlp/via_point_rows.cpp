// Via points at their given times, which are samples. A link pose is the pose residual of q(τ)
// within its tolerances, curved in q: its rows add their exact second derivatives, the
// residual's Hessian in q mapped through the sample's basis row. Joint values are rows q_i(τ),
// linear in x.

#include <cmath>
#include <string>

#include "nlp/constraint_sets.hpp"
#include "pemo/core/error.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/frame_kinematics.hpp"
#include "pose_error.hpp"

namespace pemo::tasks::detail {
namespace {

// The sample of every via point's given time (the sample grid holds them all); -1 for a free
// time (free_via_rows.cpp).
std::vector<int> viaSamples(const SplineVariables& variables, const TaskSpec& spec) {
  const auto& taus = variables.samples().taus;
  std::vector<int> samples;
  for (const ViaPoint& via : spec.viaPoints) {
    if (via.freeTime) {
      samples.push_back(-1);
      continue;
    }
    Eigen::Index k = 0;
    while (k < taus.size() && std::abs(taus[k] - via.time) >= kSameTime) ++k;
    if (k == taus.size())
      throw Error(ErrorCategory::Internal,
                  "via point time " + std::to_string(via.time) + " is not on the sample grid");
    samples.push_back(static_cast<int>(k));
  }
  return samples;
}

class ViaPoseRows final : public ConstraintSet {
 public:
  explicit ViaPoseRows(const ConstraintContext& c) : model_(c.model), variables_(c.variables) {
    const int J = variables_.numJoints();
    const int p = variables_.basis().degree();
    const std::vector<int> samples = viaSamples(variables_, c.spec);
    for (std::size_t v = 0; v < c.spec.viaPoints.size(); ++v) {
      const ViaPoint& via = c.spec.viaPoints[v];
      if (via.isJoints() || via.freeTime) continue;
      const int k = samples[v];
      vias_.push_back({&via.pose, targetFrame(c.model, via.pose), k, numRows()});
      for (int row = 0; row < poseResidualSize(via.pose); ++row) {
        const RowBounds bounds = poseResidualBounds(via.pose, row);
        addRow(k, bounds.lower, bounds.upper);
        for (int j = 0; j < J; ++j)
          for (int r = 0; r <= p; ++r)
            if (variables_.column(j, k, r) >= 0)
              addEntry(vias_.back().firstRow + row, variables_.column(j, k, r));
      }
      for (const auto& pair : variables_.spanPairs(k)) {
        addHessianEntry(pair.a, pair.e);
        hessian_.push_back({vias_.size() - 1, pair.j, pair.r, pair.i, pair.s});
      }
    }
    if (vias_.empty()) return;
    data_ = std::make_unique<multibody::Data>(c.model);
    kin_ = std::make_unique<multibody::FrameKinematics>(c.model);
    r_.resize(7);
    w3_.resize(3);
    w7_.resize(7);
    G_.resize(7, J);
    H_.resize(J, J);
    scratch_.resize(J, J);
  }

  void values(const SampleState& state, const Scatter& c) const override {
    for (const Via& via : vias_) {
      evaluate(state, via);
      const int n = poseResidualSize(*via.target);
      poseResidual(*via.target, kin_->pose, r_.head(n));
      for (int row = 0; row < n; ++row) c[static_cast<std::size_t>(via.firstRow + row)] = r_[row];
    }
  }

  void jacobian(const SampleState& state, const Scatter& values) const override {
    const int J = variables_.numJoints();
    const int p = variables_.basis().degree();
    std::size_t e = 0;
    for (const Via& via : vias_) {
      evaluate(state, via);
      const int n = poseResidualSize(*via.target);
      poseResidualJacobian(*via.target, *kin_, G_.topRows(n));
      for (int row = 0; row < n; ++row)
        for (int j = 0; j < J; ++j)
          for (int r = 0; r <= p; ++r)
            if (variables_.column(j, via.sample, r) >= 0)
              values[e++] = G_(row, j) * variables_.basisAt(0, via.sample, r);
    }
  }

  Key key(int row) const override {
    for (const Via& via : vias_)
      if (row < via.firstRow + poseResidualSize(*via.target))
        return {row - via.firstRow, variables_.samples().taus[via.sample]};
    return {row, 0.0};
  }

  // Σ_r λ_r ∂²r/∂x² = Bᵀ (Σ_r λ_r ∂²r/∂q²) B per via point, B its sample's basis row.
  void addSecondDerivatives(const SampleState& state, const Eigen::VectorXd& lambda,
                            const Scatter& values) const override {
    std::size_t e = 0;
    for (std::size_t v = 0; v < vias_.size(); ++v) {
      const Via& via = vias_[v];
      const int n = poseResidualSize(*via.target);
      Eigen::VectorXd& weights = n == 3 ? w3_ : w7_;
      weights = lambda.segment(via.firstRow, n);
      H_.setZero();
      if (!weights.isZero(0.0)) {
        evaluate(state, via);
        addPoseResidualHessian(model_, *via.target, *kin_, weights, H_, scratch_);
      }
      for (; e < hessian_.size() && hessian_[e].via == v; ++e) {
        const HessianTerm& t = hessian_[e];
        values[e] += variables_.basisAt(0, via.sample, t.r) *
                     variables_.basisAt(0, via.sample, t.s) * H_(t.j, t.i);
      }
    }
  }

 private:
  struct Via {
    const PoseTarget* target;
    multibody::BodyFrame frame;
    int sample, firstRow;
  };
  struct HessianTerm {
    std::size_t via;
    int j, r, i, s;
  };

  void evaluate(const SampleState& state, const Via& via) const {
    multibody::computeFrameJacobian(model_, *data_, via.frame, state.q.col(via.sample), *kin_);
  }

  const multibody::Model& model_;
  const SplineVariables& variables_;
  std::vector<Via> vias_;
  std::vector<HessianTerm> hessian_;  ///< parallel to hessianEntries()
  // Evaluation buffers (made only with pose via points): the sets are const to the problem,
  // their kinematics is not.
  std::unique_ptr<multibody::Data> data_;
  std::unique_ptr<multibody::FrameKinematics> kin_;
  mutable Eigen::VectorXd r_, w3_, w7_;
  mutable Eigen::MatrixXd G_, H_, scratch_;
};

class ViaJointRows final : public ConstraintSet {
 public:
  explicit ViaJointRows(const ConstraintContext& c) : variables_(c.variables) {
    const int p = variables_.basis().degree();
    const std::vector<int> samples = viaSamples(variables_, c.spec);
    for (std::size_t v = 0; v < c.spec.viaPoints.size(); ++v) {
      const ViaPoint& via = c.spec.viaPoints[v];
      if (!via.isJoints() || via.freeTime) continue;
      const int k = samples[v];
      for (int j = 0; j < variables_.numJoints(); ++j) {
        if (std::isnan(via.q[j])) continue;
        const int row = numRows();
        rows_.push_back({k, j});
        addRow(k, via.q[j] - via.jointTolerance, via.q[j] + via.jointTolerance);
        for (int r = 0; r <= p; ++r)
          if (variables_.column(j, k, r) >= 0) addEntry(row, variables_.column(j, k, r));
      }
    }
  }

  void values(const SampleState& state, const Scatter& c) const override {
    for (std::size_t row = 0; row < rows_.size(); ++row)
      c[row] = state.q(rows_[row].joint, rows_[row].sample);
  }

  void jacobian(const SampleState& state, const Scatter& values) const override {
    (void)state;
    const int p = variables_.basis().degree();
    std::size_t e = 0;
    for (const Row& w : rows_)
      for (int r = 0; r <= p; ++r)
        if (variables_.column(w.joint, w.sample, r) >= 0)
          values[e++] = variables_.basisAt(0, w.sample, r);
  }

  Key key(int row) const override {
    const Row& w = rows_[static_cast<std::size_t>(row)];
    return {w.joint, variables_.samples().taus[w.sample]};
  }

 private:
  struct Row {
    int sample, joint;
  };
  const SplineVariables& variables_;
  std::vector<Row> rows_;
};

}  // namespace

std::unique_ptr<ConstraintSet> makeViaPoseRows(const ConstraintContext& context) {
  return std::make_unique<ViaPoseRows>(context);
}

std::unique_ptr<ConstraintSet> makeViaJointRows(const ConstraintContext& context) {
  return std::make_unique<ViaJointRows>(context);
}

}  // namespace pemo::tasks::detail
