#include "nlp/sample_elements.hpp"

#include <algorithm>
#include <utility>

namespace pemo::tasks::detail {

SampleElements::SampleElements(const SplineVariables& variables, const std::vector<PlacedSet>& sets)
    : variables_(variables) {
  const int J = variables.numJoints();
  const int p = variables.basis().degree();
  const int tfIndex = variables.finalTimeIndex();
  size_ = 3 * J + (tfIndex >= 0 ? 1 : 0);
  const int spans = variables.basis().numControlPoints() - p;
  spanLocals_.assign(static_cast<std::size_t>(spans), {});
  std::vector<std::vector<int>> spanColumns(static_cast<std::size_t>(spans));
  // The lower triangle's (row, col) pairs, sorted: a sorted vector and binary searches, not a
  // map, since a chain of 160 joints has 2.5 million of them (the map took 1.5 s to build).
  std::vector<std::pair<int, int>> entries;
  for (int span = 0; span < spans; ++span) {
    auto& locals = spanLocals_[static_cast<std::size_t>(span)];
    auto& columns = spanColumns[static_cast<std::size_t>(span)];
    for (int j = 0; j < J; ++j)
      for (int r = 0; r <= p; ++r) {
        const int col = variables.boundary().freeIndex(j, span + r);
        if (col < 0) continue;
        locals.push_back({j, r});
        columns.push_back(col);
      }
    if (tfIndex >= 0) {
      locals.push_back({-1, -1});
      columns.push_back(tfIndex);
    }
    for (const int a : columns)
      for (const int b : columns)
        if (a >= b) entries.emplace_back(a, b);
  }
  for (const auto& placed : sets)
    for (const auto& e : placed.set->hessianEntries())
      entries.emplace_back(std::max(e.row, e.col), std::min(e.row, e.col));
  std::sort(entries.begin(), entries.end());
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
  structure_.clear();
  structure_.reserve(entries.size());
  for (const auto& [row, col] : entries) structure_.push_back({row, col});
  const auto position = [&entries](int row, int col) {
    const std::pair<int, int> lower{std::max(row, col), std::min(row, col)};
    return static_cast<int>(std::lower_bound(entries.begin(), entries.end(), lower) -
                            entries.begin());
  };
  std::size_t widest = 0;
  spanPositions_.assign(static_cast<std::size_t>(spans), {});
  for (int span = 0; span < spans; ++span) {
    const auto& columns = spanColumns[static_cast<std::size_t>(span)];
    auto& positions = spanPositions_[static_cast<std::size_t>(span)];
    for (const int a : columns)
      for (const int b : columns) positions.push_back(position(a, b));
    widest = std::max(widest, columns.size());
  }
  for (const auto& placed : sets) {
    std::vector<int> positions;
    for (const auto& e : placed.set->hessianEntries()) positions.push_back(position(e.row, e.col));
    setPositions_.push_back(std::move(positions));
  }
  taps_.assign(widest, Tap{});
  localBA_.resize(size_, static_cast<Eigen::Index>(widest));
}

void SampleElements::coordinates(const SampleState& state, Eigen::MatrixXd& u) const {
  const int J = variables_.numJoints();
  const double tf = state.tf;
  for (int k = 0; k < variables_.numSamples(); ++k) {
    auto uk = u.col(k);
    uk.head(J) = state.q.col(k);
    uk.segment(J, J) = tf * state.qd.col(k);
    uk.segment(2 * J, J) = tf * tf * state.qdd.col(k);
    if (variables_.finalTimeIndex() >= 0) uk[3 * J] = tf;
  }
}

void SampleElements::add(int k, const Eigen::MatrixXd& B, Eigen::Ref<Eigen::VectorXd> values) {
  const int J = variables_.numJoints();
  const auto span = static_cast<std::size_t>(variables_.samples().first[k]);
  const auto& locals = spanLocals_[span];
  const auto L = static_cast<Eigen::Index>(locals.size());
  // Column a of A has one entry per derivative order of its joint (one for t_f): B A is 3 axpys
  // a column and Aᵀ (B A) 3 products an entry, where two dense products of dynamic size spent
  // most of their time packing.
  const Eigen::Index E = B.rows();
  for (Eigen::Index a = 0; a < L; ++a) {
    const Local& local = locals[static_cast<std::size_t>(a)];
    Tap& tap = taps_[static_cast<std::size_t>(a)];
    if (local.r < 0) {
      tap = {{3 * J, 0, 0}, {1.0, 0.0, 0.0}, 1};
    } else {
      for (int order = 0; order < 3; ++order) {
        tap.row[order] = order * J + local.joint;
        tap.value[order] = variables_.basisAt(order, k, local.r);
      }
      tap.count = 3;
    }
    double* ba = localBA_.col(a).data();
    for (Eigen::Index i = 0; i < E; ++i) ba[i] = 0.0;
    for (int t = 0; t < tap.count; ++t) {
      const double* column = B.col(tap.row[t]).data();
      for (Eigen::Index i = 0; i < E; ++i) ba[i] += tap.value[t] * column[i];
    }
  }
  const auto& positions = spanPositions_[span];
  for (Eigen::Index a = 0; a < L; ++a) {
    const Tap& tap = taps_[static_cast<std::size_t>(a)];
    const int* position = &positions[static_cast<std::size_t>(a * L)];
    for (Eigen::Index b = 0; b <= a; ++b) {
      const double* ba = localBA_.col(b).data();
      double m = 0.0;
      for (int t = 0; t < tap.count; ++t) m += tap.value[t] * ba[tap.row[t]];
      values[position[b]] += m;
    }
  }
}

}  // namespace pemo::tasks::detail
