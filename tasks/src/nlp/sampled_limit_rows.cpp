#include "nlp/sampled_limit_rows.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace pemo::tasks::detail {

bool specSamplesLimit(const TaskSpec& spec, LimitKind kind, int joint) {
  const auto& c = spec.constraints;
  const auto& lim = spec.limits;
  switch (kind) {
    case LimitKind::Position:
      return c.position && (std::isfinite(lim.lower[joint]) || std::isfinite(lim.upper[joint]));
    case LimitKind::Velocity:
      return c.velocity;
    case LimitKind::Torque:
      return c.torque;
    case LimitKind::Workspace:
      return false;  // workspace_rows.cpp has its own
    case LimitKind::Acceleration:
    case LimitKind::Jerk:
      return false;  // held by the hodograph hulls
  }
  return false;
}

SampledLimitRows::SampledLimitRows(const ConstraintContext& context, Limit limit)
    : variables_(context.variables), spec_(context.spec), limit_(std::move(limit)) {
  const auto& variables = variables_;
  const int J = variables.numJoints();
  if (limit_.lower.size() == 0) {
    limit_.lower = -Eigen::VectorXd::Ones(J);
    limit_.upper = Eigen::VectorXd::Ones(J);
  }
  const LimitKind kind = limit_.kind;
  const bool interiorOnly = limit_.at == At::InteriorSamples;
  const int S = variables.numSamples();
  const auto& taus = variables.samples().taus;
  std::vector<bool> wanted(static_cast<std::size_t>(J));
  for (int k = interiorOnly ? 1 : 0; k < (interiorOnly ? S - 1 : S); ++k) {
    std::fill(wanted.begin(), wanted.end(), variables.uniformSample(k));
    for (const auto& r : context.refinement)
      if (r.kind == kind && std::abs(r.tau - taus[k]) < kSameTime && r.joint >= 0 && r.joint < J)
        wanted[static_cast<std::size_t>(r.joint)] = true;
    for (int i = 0; i < J; ++i)
      if (wanted[static_cast<std::size_t>(i)] && specSamplesLimit(spec_, kind, i)) {
        rows_.push_back({k, i});
        addRow(k, limit_.lower[i], limit_.upper[i]);
      }
  }
  const int tfIndex = variables.finalTimeIndex();
  for (int row = 0; row < numRows(); ++row) {
    const int own = rows_[static_cast<std::size_t>(row)].joint;
    const bool everyJoint = limit_.on == On::EveryJointAndFinalTime;
    for (int j = everyJoint ? 0 : own; j < (everyJoint ? J : own + 1); ++j)
      addSplineEntries(row, j);
    if (limit_.on != On::OwnJoint && tfIndex >= 0) {
      addEntry(row, tfIndex);
      columns_.push_back({-1, -1});
    }
  }
}

void SampledLimitRows::values(const SampleState& state, const Scatter& c) const {
  const Eigen::MatrixXd& quantity = state.*limit_.quantity;
  for (int row = 0; row < numRows(); ++row) {
    const Row& w = rows_[static_cast<std::size_t>(row)];
    c[static_cast<std::size_t>(row)] = quantity(w.joint, w.sample) / limit_.normalization[w.joint];
  }
}

void SampledLimitRows::addSplineEntries(int row, int joint) {
  const int k = rows_[static_cast<std::size_t>(row)].sample;
  for (int r = 0; r <= variables_.basis().degree(); ++r) {
    const int col = variables_.column(joint, k, r);
    if (col < 0) continue;
    addEntry(row, col);
    columns_.push_back({joint, r});
  }
}

ConstraintSet::Key SampledLimitRows::key(int row) const {
  const Row& w = rows_[static_cast<std::size_t>(row)];
  return {w.joint, variables_.samples().taus[w.sample]};
}

bool SampledLimitRows::samplesLimit(LimitKind kind, int joint) const {
  return kind == limit_.kind && specSamplesLimit(spec_, kind, joint);
}

bool SampledLimitRows::constrains(double tau, LimitKind kind, int joint) const {
  const auto& taus = variables_.samples().taus;
  return kind == limit_.kind && std::any_of(rows_.begin(), rows_.end(), [&](const Row& r) {
           return r.joint == joint && std::abs(taus[r.sample] - tau) < kSameTime;
         });
}

void SampledLimitRows::addElementWeights(const Eigen::VectorXd& lambda,
                                         Eigen::Ref<Eigen::MatrixXd> sWeights,
                                         Eigen::Ref<Eigen::MatrixXd> tauWeights) const {
  const int J = variables_.numJoints();
  const bool torque = limit_.quantity == &SampleState::tau;
  const int offset = limit_.quantity == &SampleState::q ? 0 : J;  // the others bound q̇ or τ
  for (int row = 0; row < numRows(); ++row) {
    const Row& w = rows_[static_cast<std::size_t>(row)];
    const double weight = lambda[row] / limit_.normalization[w.joint];
    if (torque)
      tauWeights(w.joint, w.sample) += weight;
    else
      sWeights(offset + w.joint, w.sample) += weight;
  }
}

}  // namespace pemo::tasks::detail
