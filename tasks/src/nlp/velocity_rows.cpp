// q̇_i / q̇_max,i at the interior samples, within [-1, 1].

#include "nlp/constraint_sets.hpp"
#include "nlp/sampled_limit_rows.hpp"

namespace pemo::tasks::detail {
namespace {

class VelocityRows final : public SampledLimitRows {
 public:
  explicit VelocityRows(const ConstraintContext& c)
      : SampledLimitRows(c, {LimitKind::Velocity,
                             &SampleState::qd,
                             c.spec.limits.velocity,
                             At::InteriorSamples,
                             On::OwnJointAndFinalTime,
                             {},
                             {}}) {}

  void jacobian(const SampleState& state, const Scatter& values) const override {
    const double tf = state.tf;
    for (std::size_t e = 0; e < columns_.size(); ++e) {
      const Row& w = rows_[static_cast<std::size_t>(structure()[e].row)];
      const int r = columns_[e].r;
      double v =
          r < 0 ? -state.qd(w.joint, w.sample) / tf : variables_.basisAt(1, w.sample, r) / tf;
      v /= spec_.limits.velocity[w.joint];
      values[e] = v;
    }
  }

  int elementSample(int row) const override { return rows_[static_cast<std::size_t>(row)].sample; }

  void elementGradients(const SampleState& state, Eigen::Ref<Eigen::MatrixXd> g) const override {
    const int J = variables_.numJoints();
    for (int row = 0; row < numRows(); ++row) {
      const Row& w = rows_[static_cast<std::size_t>(row)];
      const double scale = 1.0 / (state.tf * spec_.limits.velocity[w.joint]);
      g(J + w.joint, row) = scale;
      if (variables_.finalTimeIndex() >= 0) g(3 * J, row) = -state.qd(w.joint, w.sample) * scale;
    }
  }
};

}  // namespace

std::unique_ptr<ConstraintSet> makeVelocityRows(const ConstraintContext& context) {
  return std::make_unique<VelocityRows>(context);
}

}  // namespace pemo::tasks::detail
