// τ_i / τ_max,i at every sample, within [-1, 1]: the inverse dynamics couple every joint's
// control points of the sample's span.

#include "nlp/constraint_sets.hpp"
#include "nlp/sampled_limit_rows.hpp"

namespace pemo::tasks::detail {
namespace {

class TorqueRows final : public SampledLimitRows {
 public:
  explicit TorqueRows(const ConstraintContext& c)
      : SampledLimitRows(c, {LimitKind::Torque,
                             &SampleState::tau,
                             c.spec.limits.effort,
                             At::AllSamples,
                             On::EveryJointAndFinalTime,
                             {},
                             {}}) {}

  void jacobian(const SampleState& state, const Scatter& values) const override {
    const int J = variables_.numJoints();
    const double tf = state.tf;
    for (std::size_t e = 0; e < columns_.size(); ++e) {
      const Row& w = rows_[static_cast<std::size_t>(structure()[e].row)];
      const int k = w.sample;
      const auto& d = state.dtau[static_cast<std::size_t>(k)];
      const Column& en = columns_[e];
      double v = 0.0;
      if (en.r < 0) {
        v = -(d.middleCols(J, J).row(w.joint).dot(state.qd.col(k)) +
              2.0 * d.rightCols(J).row(w.joint).dot(state.qdd.col(k))) /
            tf;
      } else {
        const int j = en.joint;
        v = d(w.joint, j) * variables_.basisAt(0, k, en.r) +
            d(w.joint, J + j) * variables_.basisAt(1, k, en.r) / tf +
            d(w.joint, 2 * J + j) * variables_.basisAt(2, k, en.r) / (tf * tf);
      }
      values[e] = v / spec_.limits.effort[w.joint];
    }
  }

  int elementSample(int row) const override { return rows_[static_cast<std::size_t>(row)].sample; }

  void elementGradients(const SampleState& state, Eigen::Ref<Eigen::MatrixXd> g) const override {
    const int J = variables_.numJoints();
    const double tf = state.tf;
    for (int row = 0; row < numRows(); ++row) {
      const Row& w = rows_[static_cast<std::size_t>(row)];
      const int k = w.sample;
      const auto d = state.dtau[static_cast<std::size_t>(k)].row(w.joint);
      const double scale = 1.0 / spec_.limits.effort[w.joint];
      auto gr = g.col(row);
      gr.head(J) = scale * d.head(J).transpose();
      gr.segment(J, J) = scale / tf * d.segment(J, J).transpose();
      gr.segment(2 * J, J) = scale / (tf * tf) * d.tail(J).transpose();
      if (variables_.finalTimeIndex() >= 0)
        gr[3 * J] = -scale / tf *
                    (d.segment(J, J).dot(state.qd.col(k)) + 2.0 * d.tail(J).dot(state.qdd.col(k)));
    }
  }
};

}  // namespace

std::unique_ptr<ConstraintSet> makeTorqueRows(const ConstraintContext& context) {
  return std::make_unique<TorqueRows>(context);
}

}  // namespace pemo::tasks::detail
