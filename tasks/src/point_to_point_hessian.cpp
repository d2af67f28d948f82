// The partitioned quasi-Newton Hessian of PointToPointProblem (see its header). Ipopt with its
// limited-memory BFGS needs about 1 500 iterations on the joint-load task: six pairs cannot
// hold the curvature of a hundred samples. A sample's Lagrangian terms depend on only 3J spline
// coordinates (and t_f), so one small matrix per sample learns its curvature from few steps.

#include <algorithm>
#include <map>
#include <utility>

#include "pemo/tasks/point_to_point.hpp"

#include "pemo/core/error.hpp"
#include "problem_helpers.hpp"

namespace pemo::tasks {

using detail::basisAt;

bool PointToPointProblem::hasHessian() const {
  // The elements learn from exact gradients; a finite-difference run (kept to show what exact
  // derivatives buy) must not get them through the back door.
  return spec_.hessian == HessianApproximation::PartitionedSr1 && !spec_.finiteDifferences;
}

void PointToPointProblem::buildHessianStructure() {
  if (!hasHessian()) return;
  const int J = model_.nq();
  const int p = basis_.degree();
  const int S = samples_.numSamples();
  const int spans = basis_.numControlPoints() - p;
  spanLocals_.assign(static_cast<std::size_t>(spans), {});
  std::vector<std::vector<int>> spanColumns(static_cast<std::size_t>(spans));
  std::map<std::pair<int, int>, int> position;  // (row, col) of the lower triangle
  for (int span = 0; span < spans; ++span) {
    auto& locals = spanLocals_[static_cast<std::size_t>(span)];
    auto& columns = spanColumns[static_cast<std::size_t>(span)];
    for (int j = 0; j < J; ++j)
      for (int r = 0; r <= p; ++r) {
        const int col = boundary_.freeIndex(j, span + r);
        if (col < 0) continue;
        locals.push_back({j, r});
        columns.push_back(col);
      }
    if (finalTimeIndex_ >= 0) {
      locals.push_back({-1, -1});
      columns.push_back(finalTimeIndex_);
    }
    for (const int a : columns)
      for (const int b : columns)
        if (a >= b) position.emplace(std::make_pair(a, b), 0);
  }
  hessianStructure_.clear();
  for (auto& [entry, index] : position) {
    index = static_cast<int>(hessianStructure_.size());
    hessianStructure_.push_back({entry.first, entry.second});
  }
  std::size_t widest = 0;
  spanPositions_.assign(static_cast<std::size_t>(spans), {});
  for (int span = 0; span < spans; ++span) {
    const auto& columns = spanColumns[static_cast<std::size_t>(span)];
    auto& positions = spanPositions_[static_cast<std::size_t>(span)];
    for (const int a : columns)
      for (const int b : columns)
        positions.push_back(position.count({a, b}) ? position.at({a, b}) : position.at({b, a}));
    widest = std::max(widest, columns.size());
  }
  finalTimePositions_.assign(static_cast<std::size_t>(numVariables_), -1);
  if (finalTimeIndex_ >= 0)
    for (int col = 0; col < numVariables_; ++col) {
      const auto it = position.find({finalTimeIndex_, col});
      if (it != position.end()) finalTimePositions_[static_cast<std::size_t>(col)] = it->second;
    }

  const int E = elementSize_;
  elements_.assign(static_cast<std::size_t>(S), solvers::Sr1Matrix(E));
  coords_.resize(E, S);
  prevCoords_.resize(E, S);
  prevCostBasis_.resize(E, S);
  rowBasis_ = Eigen::MatrixXd::Zero(E, numConstraints());
  prevRowBasis_ = rowBasis_;
  gNew_.resize(E, S);
  gOld_.resize(E, S);
  taps_.assign(widest, Tap{});
  localBA_.resize(E, static_cast<Eigen::Index>(widest));
  prevX_.resize(numVariables_);
  hessianGrad_.resize(numVariables_);
  hessianJac_.resize(static_cast<Eigen::Index>(structure_.size()));
}

void PointToPointProblem::elementGradients(double tf) {
  const int J = model_.nq();
  const int S = samples_.numSamples();
  const bool freeTime = finalTimeIndex_ >= 0;
  for (int k = 0; k < S; ++k) {
    auto u = coords_.col(k);
    u.head(J) = stateQ_.col(k);
    u.segment(J, J) = tf * stateQd_.col(k);
    u.segment(2 * J, J) = tf * tf * stateQdd_.col(k);
    if (freeTime) u[3 * J] = tf;
  }
  const auto& lim = spec_.limits;
  for (int row = 0; row < numConstraints(); ++row) {
    const Row& w = rows_[row];
    auto g = rowBasis_.col(row);
    const int k = w.sample;
    // Position and hull rows are linear in u (hull rows get exact terms in assembleHessian).
    if (w.kind == RowKind::Velocity) {
      const double scale = 1.0 / (tf * lim.velocity[w.joint]);
      g[J + w.joint] = scale;
      if (freeTime) g[3 * J] = -stateQd_(w.joint, k) * scale;
    } else if (w.kind == RowKind::Torque) {
      const auto d = dtau_[k].row(w.joint);
      const double scale = 1.0 / lim.effort[w.joint];
      g.head(J) = scale * d.head(J).transpose();
      g.segment(J, J) = scale / tf * d.segment(J, J).transpose();
      g.segment(2 * J, J) = scale / (tf * tf) * d.tail(J).transpose();
      if (freeTime)
        g[3 * J] = -scale / tf *
                   (d.segment(J, J).dot(stateQd_.col(k)) + 2.0 * d.tail(J).dot(stateQdd_.col(k)));
    }
  }
}

void PointToPointProblem::updateElements(const Eigen::VectorXd& x, double objFactor,
                                         const Eigen::VectorXd& lambda) {
  if (hessianStarted_ && x != prevX_) {
    // Both gradients at the multipliers of this call, so y is the change of one function.
    gNew_.noalias() = objFactor * costBasis_;
    gOld_.noalias() = objFactor * prevCostBasis_;
    for (int row = 0; row < numConstraints(); ++row) {
      const RowKind kind = rows_[row].kind;
      if (kind != RowKind::Velocity && kind != RowKind::Torque) continue;
      gNew_.col(rows_[row].sample) += lambda[row] * rowBasis_.col(row);
      gOld_.col(rows_[row].sample) += lambda[row] * prevRowBasis_.col(row);
    }
    gNew_ -= gOld_;
    prevCoords_ = coords_ - prevCoords_;
    for (int k = 0; k < samples_.numSamples(); ++k) {
      if (elements_[static_cast<std::size_t>(k)].update(prevCoords_.col(k), gNew_.col(k)))
        ++hessianUpdates_.applied;
      else
        ++hessianUpdates_.skipped;
    }
  }
  prevX_ = x;
  prevCoords_.swap(coords_);
  prevCostBasis_.swap(costBasis_);
  prevRowBasis_.swap(rowBasis_);
  derivativesCurrent_ = false;  // costBasis_ now holds the previous point's
  hessianStarted_ = true;
}

void PointToPointProblem::evalHessian(const Eigen::VectorXd& x, double objFactor,
                                      const Eigen::VectorXd& lambda,
                                      Eigen::Ref<Eigen::VectorXd> values) {
  if (!hasHessian()) throw InputError("point-to-point problem: no Hessian (limited memory)");
  if (lambda.size() != numConstraints())
    throw InputError("point-to-point problem: lambda has the wrong size");
  detail::ScopedTimer timer(evaluationTime_);
  // Ipopt asks for the Jacobian at the same point just before: its pass is still in place.
  if (!(derivativesCurrent_ && x == derivativeX_)) exactDerivatives(x, hessianGrad_, hessianJac_);
  const double tf = finalTime(x);
  elementGradients(tf);
  updateElements(x, objFactor, lambda);
  assembleHessian(tf, lambda, values);
}

void PointToPointProblem::assembleHessian(double tf, const Eigen::VectorXd& lambda,
                                          Eigen::Ref<Eigen::VectorXd> values) {
  const int J = model_.nq();
  values.setZero();
  for (int k = 0; k < samples_.numSamples(); ++k) {
    const auto& element = elements_[static_cast<std::size_t>(k)];
    if (!element.started()) continue;
    const Eigen::MatrixXd& B = element.matrix();
    const auto span = static_cast<std::size_t>(samples_.first[k]);
    const auto& locals = spanLocals_[span];
    const auto L = static_cast<Eigen::Index>(locals.size());
    // Column a of the chain-rule matrix A (u = A x_local) has one entry per derivative order of
    // its joint (one for t_f): B A is 3 axpys a column and Aᵀ (B A) 3 products an entry. Two
    // dense products of dynamic size spent most of their time packing: 5.7 % of a joint_load
    // solve's instructions, this 2.9 % (callgrind).
    const Eigen::Index E = B.rows();
    for (Eigen::Index a = 0; a < L; ++a) {
      const Entry& en = locals[static_cast<std::size_t>(a)];
      Tap& tap = taps_[static_cast<std::size_t>(a)];
      if (en.r < 0) {
        tap = {{3 * J, 0, 0}, {1.0, 0.0, 0.0}, 1};
      } else {
        for (int order = 0; order < 3; ++order) {
          tap.row[order] = order * J + en.joint;
          tap.value[order] = basisAt(samples_.N[order], k, en.r);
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
  if (finalTimeIndex_ < 0) return;
  // Hull row h·d_j / (t_f q̇_max) with c = h·d_j: ∂²/∂d∂t_f = -h / (t_f² q̇_max) and
  // ∂²/∂t_f² = 2c / (t_f³ q̇_max).
  const auto& lim = spec_.limits;
  const int tfPosition = finalTimePositions_[static_cast<std::size_t>(finalTimeIndex_)];
  for (int row = 0; row < numConstraints(); ++row) {
    const Row& w = rows_[row];
    if (w.kind != RowKind::VelocityHull || lambda[row] == 0.0) continue;
    const double scale = lambda[row] / (tf * tf * lim.velocity[w.joint]);
    double c = 0.0;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(hodograph_, w.sample); it;
         ++it) {
      const int cp = static_cast<int>(it.col());
      c += it.value() * D_(w.joint, cp);
      const int col = boundary_.freeIndex(w.joint, cp);
      if (col >= 0)
        values[finalTimePositions_[static_cast<std::size_t>(col)]] -= scale * it.value();
    }
    values[tfPosition] += 2.0 * scale * c / tf;
  }
}

}  // namespace pemo::tasks
