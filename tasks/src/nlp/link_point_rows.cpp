// Rows on link points p(q(t_k)): w · p within [lower, upper] per row of a workspace bound, at
// every uniform sample where q depends on x and at the refinement samples of that bound. p is
// curved in q: these rows add their exact second derivatives, the position Hessian of the link
// point mapped through the sample's basis row.

#include <cmath>

#include "nlp/constraint_sets.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/frame_kinematics.hpp"
#include "workspace_margin.hpp"

namespace pemo::tasks::detail {
namespace {

/// Rows of one bound on one link point.
struct PointBound {
  multibody::BodyFrame frame;
  std::vector<WorkspaceRow> rows;
};

class LinkPointRows final : public ConstraintSet {
 public:
  LinkPointRows(const ConstraintContext& c, std::vector<PointBound> bounds)
      : model_(c.model), variables_(c.variables) {
    const int J = variables_.numJoints();
    const int S = variables_.numSamples();
    const int p = variables_.basis().degree();
    const auto& taus = variables_.samples().taus;
    if (bounds.empty()) return;
    data_ = std::make_unique<multibody::Data>(c.model);
    kin_ = std::make_unique<multibody::FrameKinematics>(c.model);
    H_.resize(J, J);
    scratch_.resize(J, J);
    for (PointBound& b : bounds) {
      frames_.push_back(b.frame);
      rowsOf_.push_back(std::move(b.rows));
    }
    for (int k = 0; k < S; ++k) {
      bool free = false;
      for (int j = 0; j < J; ++j)
        for (int r = 0; r <= p; ++r) free = free || variables_.column(j, k, r) >= 0;
      if (!free) continue;  // q(t_k) is fixed there (the ends): nothing to constrain
      bool any = false;
      for (std::size_t b = 0; b < frames_.size(); ++b) {
        bool wanted = variables_.uniformSample(k);
        for (const auto& ref : c.refinement)
          wanted =
              wanted || (ref.kind == LimitKind::Workspace && ref.joint == static_cast<int>(b) &&
                         std::abs(ref.tau - taus[k]) < kSameTime);
        if (!wanted) continue;
        any = true;
        for (std::size_t w = 0; w < rowsOf_[b].size(); ++w) {
          const int row = numRows();
          rows_.push_back({k, static_cast<int>(b), static_cast<int>(w)});
          addRow(k, rowsOf_[b][w].lower, rowsOf_[b][w].upper);
          for (int j = 0; j < J; ++j)
            for (int r = 0; r <= p; ++r)
              if (variables_.column(j, k, r) >= 0) addEntry(row, variables_.column(j, k, r));
        }
      }
      if (!any) continue;
      // Second derivatives couple every free control point of the sample's span.
      for (const auto& pair : variables_.spanPairs(k)) {
        addHessianEntry(pair.a, pair.e);
        hessian_.push_back({k, pair.j, pair.r, pair.i, pair.s});
      }
    }
  }

  void values(const SampleState& state, const Scatter& c) const override {
    for (std::size_t row = 0; row < rows_.size(); ++row) {
      const Row& w = rows_[row];
      evaluate(state, w.sample, w.bound);
      c[row] = rowsOf_[static_cast<std::size_t>(w.bound)][static_cast<std::size_t>(w.row)].w.dot(
          kin_->pose.translation());
    }
  }

  void jacobian(const SampleState& state, const Scatter& values) const override {
    const int J = variables_.numJoints();
    const int p = variables_.basis().degree();
    std::size_t e = 0;
    for (const Row& w : rows_) {
      evaluate(state, w.sample, w.bound);
      const Eigen::Vector3d& dir =
          rowsOf_[static_cast<std::size_t>(w.bound)][static_cast<std::size_t>(w.row)].w;
      for (int j = 0; j < J; ++j) {
        const double dq = dir.dot(kin_->jacobian.col(j).head<3>());
        for (int r = 0; r <= p; ++r)
          if (variables_.column(j, w.sample, r) >= 0)
            values[e++] = dq * variables_.basisAt(0, w.sample, r);
      }
    }
  }

  Key key(int row) const override {
    const Row& w = rows_[static_cast<std::size_t>(row)];
    return {3 * w.bound + w.row, variables_.samples().taus[w.sample]};
  }

  bool samplesLimit(LimitKind kind, int joint) const override {
    return kind == LimitKind::Workspace && joint >= 0 && joint < static_cast<int>(frames_.size());
  }

  bool constrains(double tau, LimitKind kind, int joint) const override {
    if (kind != LimitKind::Workspace) return false;
    const auto& taus = variables_.samples().taus;
    for (const Row& w : rows_)
      if (w.bound == joint && std::abs(taus[w.sample] - tau) < kSameTime) return true;
    return false;
  }

  // Σ λ_r w_r · ∂²p/∂x² = Σ_bounds Bᵀ H_q(Σ λ_r w_r) B at each sample, B the basis row.
  void addSecondDerivatives(const SampleState& state, const Eigen::VectorXd& lambda,
                            const Scatter& values) const override {
    std::size_t e = 0;
    std::size_t row = 0;
    while (row < rows_.size()) {
      const int k = rows_[row].sample;
      H_.setZero();
      for (; row < rows_.size() && rows_[row].sample == k; ++row) {
        const Row& w = rows_[row];
        if (lambda[static_cast<Eigen::Index>(row)] == 0.0) continue;
        evaluate(state, k, w.bound);
        const Eigen::Vector3d weight =
            lambda[static_cast<Eigen::Index>(row)] *
            rowsOf_[static_cast<std::size_t>(w.bound)][static_cast<std::size_t>(w.row)].w;
        multibody::computeFramePositionHessian(model_, *kin_, weight, scratch_);
        H_ += scratch_;
      }
      for (; e < hessian_.size() && hessian_[e].sample == k; ++e) {
        const HessianTerm& t = hessian_[e];
        values[e] += variables_.basisAt(0, k, t.r) * variables_.basisAt(0, k, t.s) * H_(t.j, t.i);
      }
    }
  }

 private:
  struct Row {
    int sample, bound, row;
  };
  struct HessianTerm {
    int sample, j, r, i, s;
  };

  void evaluate(const SampleState& state, int k, int bound) const {
    multibody::computeFrameJacobian(model_, *data_, frames_[static_cast<std::size_t>(bound)],
                                    state.q.col(k), *kin_);
  }

  const multibody::Model& model_;
  const SplineVariables& variables_;
  std::vector<multibody::BodyFrame> frames_;
  std::vector<std::vector<WorkspaceRow>> rowsOf_;
  std::vector<Row> rows_;
  std::vector<HessianTerm> hessian_;  ///< parallel to hessianEntries()
  // Evaluation buffers (made only with bounds): the sets are const to the problem, their
  // kinematics is not.
  std::unique_ptr<multibody::Data> data_;
  std::unique_ptr<multibody::FrameKinematics> kin_;
  mutable Eigen::MatrixXd H_, scratch_;
};

}  // namespace

std::unique_ptr<ConstraintSet> makeWorkspaceRows(const ConstraintContext& context) {
  std::vector<PointBound> bounds;
  for (const WorkspaceBound& b : context.spec.workspace)
    bounds.push_back({workspaceFrame(context.model, b), workspaceRows(b)});
  return std::make_unique<LinkPointRows>(context, std::move(bounds));
}

}  // namespace pemo::tasks::detail
