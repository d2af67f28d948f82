// q_i at the interior samples, within [q_min,i, q_max,i]: linear in x, with no t_f entry since
// the samples sit at fixed normalized times.

#include "nlp/constraint_sets.hpp"
#include "nlp/sampled_limit_rows.hpp"

namespace pemo::tasks::detail {
namespace {

class PositionRows final : public SampledLimitRows {
 public:
  explicit PositionRows(const ConstraintContext& c)
      : SampledLimitRows(c, {LimitKind::Position, &SampleState::q,
                             Eigen::VectorXd::Ones(c.variables.numJoints()), At::InteriorSamples,
                             On::OwnJoint, c.spec.limits.lower, c.spec.limits.upper}) {}

  void jacobian(const SampleState& state, const Scatter& values) const override {
    (void)state;
    for (std::size_t e = 0; e < columns_.size(); ++e) {
      const int k = rows_[static_cast<std::size_t>(structure()[e].row)].sample;
      values[e] = variables_.basisAt(0, k, columns_[e].r);
    }
  }
};

}  // namespace

std::unique_ptr<ConstraintSet> makePositionRows(const ConstraintContext& context) {
  return std::make_unique<PositionRows>(context);
}

}  // namespace pemo::tasks::detail
