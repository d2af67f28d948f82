#include "pemo/tasks/point_to_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "pemo/core/error.hpp"
#include "pemo/multibody/derivatives.hpp"
#include "pemo/multibody/dynamics.hpp"
#include "pemo/spline/hodograph.hpp"
#include "pemo/spline/initial_guess.hpp"
#include "problem_helpers.hpp"

namespace pemo::tasks {
namespace {

using detail::basisAt;
using detail::ScopedTimer;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSameTime = 1e-12;

Eigen::VectorXd sampleGrid(int samples, const std::vector<RefinementRow>& extra) {
  std::vector<double> taus;
  for (int k = 0; k < samples; ++k) taus.push_back(static_cast<double>(k) / (samples - 1));
  for (const auto& row : extra) {
    if (!(row.tau > 0.0 && row.tau < 1.0))
      throw InputError("refinement sample time outside (0, 1)");
    taus.push_back(row.tau);
  }
  std::sort(taus.begin(), taus.end());
  taus.erase(std::unique(taus.begin(), taus.end(),
                         [](double a, double b) { return std::abs(a - b) < kSameTime; }),
             taus.end());
  return Eigen::Map<const Eigen::VectorXd>(taus.data(), static_cast<Eigen::Index>(taus.size()));
}

}  // namespace

PointToPointProblem::PointToPointProblem(const multibody::Model& model, const TaskSpec& spec,
                                         CostInstance& cost,
                                         const std::vector<RefinementRow>& refinement)
    : model_(model),
      spec_(spec),
      cost_(cost),
      basis_(spec.trajectory.degree, spec.trajectory.controlPoints),
      boundary_(spec.trajectory.controlPoints, spec.start, spec.goal,
                spec.trajectory.zeroEndAcceleration),
      samples_(spline::sampleBasis(basis_, sampleGrid(spec.trajectory.samples, refinement), 2)),
      data_(model) {
  const int J = model.nq();
  if (spec.start.size() != J || spec.goal.size() != J || cost.nq() != J)
    throw InputError(spec.file + ": start, goal and cost must have one entry per joint (" +
                     std::to_string(J) + ")");
  const int K = spec.trajectory.samples;
  const int S = samples_.numSamples();
  weights_ = Eigen::VectorXd::Zero(S);
  const double h = 1.0 / (K - 1);
  for (int k = 0; k < S; ++k)
    if (uniformSample(k)) weights_[k] = k == 0 || k == S - 1 ? h / 2 : h;
  hodograph_ = spline::derivativeControlPoints(basis_, 1).map;

  numVariables_ = boundary_.numFree() + (spec.trajectory.finalTime.free ? 1 : 0);
  finalTimeIndex_ = spec.trajectory.finalTime.free ? boundary_.numFree() : -1;
  xLower_ = Eigen::VectorXd::Constant(numVariables_, -kInf);
  xUpper_ = Eigen::VectorXd::Constant(numVariables_, kInf);
  if (spec.constraints.positionHull)
    for (int v = 0; v < boundary_.numFree(); ++v) {
      const int joint = boundary_.index(v).joint;
      xLower_[v] = spec.limits.lower[joint];
      xUpper_[v] = spec.limits.upper[joint];
    }
  if (finalTimeIndex_ >= 0) {
    xLower_[finalTimeIndex_] = spec.trajectory.finalTime.lower;
    xUpper_[finalTimeIndex_] = spec.trajectory.finalTime.upper;
  }
  buildRows(refinement);
  buildStructure();

  data_.requestWrenchDerivatives(cost.wrenchJointIndices());
  D_.resize(J, basis_.numControlPoints());
  q_.resize(J);
  qd_.resize(J);
  qdd_.resize(J);
  gq_.resize(J);
  gqd_.resize(J);
  gqdd_.resize(J);
  stateTau_.resize(J, S);
  stateQ_.resize(J, S);
  stateQd_.resize(J, S);
  stateQdd_.resize(J, S);
  dtau_.assign(S, Eigen::MatrixXd::Zero(J, 3 * J));
  costSample_ = cost.makeSample();
  costGradient_ = cost.makeGradient();
  elementSize_ = 3 * J + (finalTimeIndex_ >= 0 ? 1 : 0);
  costBasis_ = Eigen::MatrixXd::Zero(elementSize_, S);
  derivativeX_.resize(numVariables_);
  buildHessianStructure();
  x0_ = initialVariables();
  double f0 = 0.0;
  Eigen::VectorXd c0(numConstraints());
  try {
    computeValues(x0_, f0, c0);
  } catch (const Error&) {
    // A cost that fails at the guess fails again at the solve's first evaluation, which ends
    // the solve with status evaluation_error and the guess as its result; until then the
    // objective is left unscaled.
    f0 = 1.0;
  }
  objectiveScale_ = 1.0 / std::max(1.0, std::abs(f0));
}

bool PointToPointProblem::uniformSample(int k) const {
  const double scaled = samples_.taus[k] * (spec_.trajectory.samples - 1);
  return std::abs(scaled - std::round(scaled)) < 1e-9;
}

void PointToPointProblem::buildRows(const std::vector<RefinementRow>& refinement) {
  const int J = model_.nq();
  const int S = samples_.numSamples();
  const auto& c = spec_.constraints;
  const auto& lim = spec_.limits;
  rows_.clear();
  std::vector<double> lower, upper;
  auto add = [&](RowKind kind, int sample, int joint, double lo, double up) {
    rows_.push_back({kind, sample, joint});
    lower.push_back(lo);
    upper.push_back(up);
  };
  // kind * J + joint -> wanted at this sample
  std::vector<bool> wanted(static_cast<std::size_t>(3 * J));
  for (int k = 0; k < S; ++k) {
    // At both ends q and q̇ are fixed by the boundary map, so those rows would be constant.
    const bool interior = k > 0 && k < S - 1;
    std::fill(wanted.begin(), wanted.end(), uniformSample(k));
    for (const auto& r : refinement)
      if (std::abs(r.tau - samples_.taus[k]) < kSameTime && r.joint >= 0 && r.joint < J)
        wanted[static_cast<std::size_t>(static_cast<int>(r.kind) * J + r.joint)] = true;
    const auto want = [&](LimitKind kind, int i) {
      return samplesLimit(kind, i) &&
             wanted[static_cast<std::size_t>(static_cast<int>(kind) * J + i)];
    };
    for (int i = 0; interior && i < J; ++i)
      if (want(LimitKind::Position, i)) add(RowKind::Position, k, i, lim.lower[i], lim.upper[i]);
    for (int i = 0; interior && i < J; ++i)
      if (want(LimitKind::Velocity, i)) add(RowKind::Velocity, k, i, -1.0, 1.0);
    for (int i = 0; i < J; ++i)
      if (want(LimitKind::Torque, i)) add(RowKind::Torque, k, i, -1.0, 1.0);
  }
  if (c.velocityHull)
    for (int i = 0; i < J; ++i)
      for (int m = 0; m < hodograph_.rows(); ++m) {
        bool free = false;
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(hodograph_, m); it;
             ++it)
          free = free || boundary_.freeIndex(i, static_cast<int>(it.col())) >= 0;
        if (free) add(RowKind::VelocityHull, m, i, -1.0, 1.0);
      }
  cLower_ = Eigen::Map<Eigen::VectorXd>(lower.data(), static_cast<Eigen::Index>(lower.size()));
  cUpper_ = Eigen::Map<Eigen::VectorXd>(upper.data(), static_cast<Eigen::Index>(upper.size()));
}

void PointToPointProblem::buildStructure() {
  const int J = model_.nq();
  const int p = basis_.degree();
  structure_.clear();
  entries_.clear();
  auto add = [&](int row, int col, int joint, int r) {
    structure_.push_back({row, col});
    entries_.push_back({joint, r});
  };
  for (int row = 0; row < static_cast<int>(rows_.size()); ++row) {
    const Row& w = rows_[row];
    const int first = samples_.first[w.kind == RowKind::VelocityHull ? 0 : w.sample];
    switch (w.kind) {
      case RowKind::Position:
      case RowKind::Velocity:
        for (int r = 0; r <= p; ++r) {
          const int col = boundary_.freeIndex(w.joint, first + r);
          if (col >= 0) add(row, col, w.joint, r);
        }
        break;
      case RowKind::Torque:
        for (int j = 0; j < J; ++j)
          for (int r = 0; r <= p; ++r) {
            const int col = boundary_.freeIndex(j, first + r);
            if (col >= 0) add(row, col, j, r);
          }
        break;
      case RowKind::VelocityHull:
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(hodograph_, w.sample);
             it; ++it) {
          const int col = boundary_.freeIndex(w.joint, static_cast<int>(it.col()));
          if (col >= 0) add(row, col, w.joint, static_cast<int>(it.col()));
        }
        break;
    }
    // Position rows do not depend on t_f: the samples sit at fixed normalized times.
    if (finalTimeIndex_ >= 0 && w.kind != RowKind::Position) add(row, finalTimeIndex_, -1, -1);
  }
}

bool PointToPointProblem::samplesLimit(LimitKind kind, int joint) const {
  const auto& c = spec_.constraints;
  const auto& lim = spec_.limits;
  switch (kind) {
    case LimitKind::Position:
      return c.position && (std::isfinite(lim.lower[joint]) || std::isfinite(lim.upper[joint]));
    case LimitKind::Velocity:
      return c.velocity;
    case LimitKind::Torque:
      return c.torque;
  }
  return false;
}

bool PointToPointProblem::constrains(double tau, LimitKind kind, int joint) const {
  const RowKind wanted = kind == LimitKind::Position   ? RowKind::Position
                         : kind == LimitKind::Velocity ? RowKind::Velocity
                                                       : RowKind::Torque;
  return std::any_of(rows_.begin(), rows_.end(), [&](const Row& r) {
    return r.kind == wanted && r.joint == joint &&
           std::abs(samples_.taus[r.sample] - tau) < kSameTime;
  });
}

Eigen::VectorXd PointToPointProblem::multipliersFrom(const PointToPointProblem& previous,
                                                     const Eigen::VectorXd& lambda) const {
  if (lambda.size() != previous.numConstraints())
    throw InputError("point-to-point problem: " + std::to_string(lambda.size()) +
                     " multipliers for " + std::to_string(previous.numConstraints()) + " rows");
  // A row is (kind, joint, where): the sample time, or the hodograph point of a hull row.
  struct Key {
    RowKind kind;
    int joint;
    double where;
  };
  const auto keyOf = [](const PointToPointProblem& p, const Row& r) {
    return Key{r.kind, r.joint,
               r.kind == RowKind::VelocityHull ? static_cast<double>(r.sample)
                                               : p.samples_.taus[r.sample]};
  };
  const auto before = [](const Key& a, const Key& b) {
    if (a.kind != b.kind) return a.kind < b.kind;
    if (a.joint != b.joint) return a.joint < b.joint;
    return a.where < b.where - kSameTime;
  };
  std::vector<std::pair<Key, int>> old;
  old.reserve(previous.rows_.size());
  for (int r = 0; r < previous.numConstraints(); ++r)
    old.push_back({keyOf(previous, previous.rows_[r]), r});
  std::sort(old.begin(), old.end(),
            [&](const auto& a, const auto& b) { return before(a.first, b.first); });
  Eigen::VectorXd carried = Eigen::VectorXd::Zero(numConstraints());
  for (int r = 0; r < numConstraints(); ++r) {
    const Key key = keyOf(*this, rows_[r]);
    const auto it = std::lower_bound(old.begin(), old.end(), key, [&](const auto& a, const Key& k) {
      return before(a.first, k);
    });
    if (it != old.end() && !before(key, it->first)) carried[r] = lambda[it->second];
  }
  return carried;
}

double PointToPointProblem::finalTime(const Eigen::VectorXd& x) const {
  return finalTimeIndex_ >= 0 ? x[finalTimeIndex_] : spec_.trajectory.finalTime.value;
}

void PointToPointProblem::expand(const Eigen::VectorXd& x) {
  if (x.size() != numVariables_)
    throw InputError("point-to-point problem: x has " + std::to_string(x.size()) +
                     " entries, expected " + std::to_string(numVariables_));
  boundary_.expand(x.head(boundary_.numFree()), D_);
}

void PointToPointProblem::stateAt(int k, double tf) {
  const int p = basis_.degree();
  const int first = samples_.first[k];
  q_.setZero();
  qd_.setZero();
  qdd_.setZero();
  for (int r = 0; r <= p; ++r) {
    q_ += D_.col(first + r) * basisAt(samples_.N[0], k, r);
    qd_ += D_.col(first + r) * basisAt(samples_.N[1], k, r);
    qdd_ += D_.col(first + r) * basisAt(samples_.N[2], k, r);
  }
  qd_ /= tf;
  qdd_ /= tf * tf;
}

void PointToPointProblem::fillCostSample(int k, double tf) {
  costSample_.t = samples_.taus[k] * tf;
  costSample_.q = q_;
  costSample_.qd = qd_;
  costSample_.qdd = qdd_;
  costSample_.tau = data_.tau;
  const auto& indices = cost_.wrenchJointIndices();
  for (std::size_t w = 0; w < indices.size(); ++w)
    costSample_.wrench.col(static_cast<Eigen::Index>(w)) = data_.wrench[indices[w]];
}

void PointToPointProblem::evalValues(const Eigen::VectorXd& x, double& f,
                                     Eigen::Ref<Eigen::VectorXd> c) {
  ScopedTimer timer(evaluationTime_);
  computeValues(x, f, c);
}

void PointToPointProblem::computeValues(const Eigen::VectorXd& x, double& f,
                                        Eigen::Ref<Eigen::VectorXd> c) {
  derivativesCurrent_ = false;  // the per-sample state below is overwritten
  expand(x);
  const double tf = finalTime(x);
  const int S = samples_.numSamples();
  f = 0.0;
  for (int k = 0; k < S; ++k) {
    stateAt(k, tf);
    multibody::computeInverseDynamics(model_, data_, q_, qd_, qdd_);
    stateQ_.col(k) = q_;
    stateQd_.col(k) = qd_;
    stateTau_.col(k) = data_.tau;
    const bool terminal = k == S - 1 && cost_.hasTerminal();
    if (weights_[k] == 0.0 && !terminal) continue;
    fillCostSample(k, tf);
    if (weights_[k] != 0.0) f += tf * weights_[k] * cost_.running(costSample_, costGradient_);
    if (terminal) f += cost_.terminal(costSample_, costGradient_);
  }
  f *= objectiveScale_;
  for (int row = 0; row < static_cast<int>(rows_.size()); ++row) {
    const Row& w = rows_[row];
    const auto& lim = spec_.limits;
    switch (w.kind) {
      case RowKind::Position:
        c[row] = stateQ_(w.joint, w.sample);
        break;
      case RowKind::Velocity:
        c[row] = stateQd_(w.joint, w.sample) / lim.velocity[w.joint];
        break;
      case RowKind::Torque:
        c[row] = stateTau_(w.joint, w.sample) / lim.effort[w.joint];
        break;
      case RowKind::VelocityHull:
        c[row] = hodograph_.row(w.sample).dot(D_.row(w.joint)) / (tf * lim.velocity[w.joint]);
        break;
    }
  }
}

void PointToPointProblem::evalDerivatives(const Eigen::VectorXd& x,
                                          Eigen::Ref<Eigen::VectorXd> grad,
                                          Eigen::Ref<Eigen::VectorXd> jacValues) {
  ScopedTimer timer(evaluationTime_);
  if (spec_.finiteDifferences)
    finiteDifferenceDerivatives(x, grad, jacValues);
  else
    exactDerivatives(x, grad, jacValues);
}

void PointToPointProblem::exactDerivatives(const Eigen::VectorXd& x,
                                           Eigen::Ref<Eigen::VectorXd> grad,
                                           Eigen::Ref<Eigen::VectorXd> jacValues) {
  expand(x);
  const double tf = finalTime(x);
  const int S = samples_.numSamples();
  const int J = model_.nq();
  const int p = basis_.degree();
  const auto& indices = cost_.wrenchJointIndices();
  grad.setZero();
  costBasis_.setZero();
  for (int k = 0; k < S; ++k) {
    stateAt(k, tf);
    multibody::computeInverseDynamicsDerivatives(model_, data_, q_, qd_, qdd_, indices);
    stateQ_.col(k) = q_;
    stateQd_.col(k) = qd_;
    stateQdd_.col(k) = qdd_;
    stateTau_.col(k) = data_.tau;
    dtau_[k].leftCols(J) = data_.dtau_dq;
    dtau_[k].middleCols(J, J) = data_.dtau_dqd;
    dtau_[k].rightCols(J) = data_.dtau_dqdd;

    const bool terminal = k == S - 1 && cost_.hasTerminal();
    if (weights_[k] == 0.0 && !terminal) continue;
    fillCostSample(k, tf);
    // The running term carries the quadrature factor t_f w_k; the terminal term factor 1.
    for (int term = 0; term < 2; ++term) {
      const bool running = term == 0;
      if (running ? weights_[k] == 0.0 : !terminal) continue;
      const double value = running ? cost_.running(costSample_, costGradient_)
                                   : cost_.terminal(costSample_, costGradient_);
      const double factor = running ? tf * weights_[k] : 1.0;
      const auto& g = costGradient_;
      // noalias: products into preallocated vectors, no temporaries in the per-sample loop.
      gq_ = g.q;
      gqd_ = g.qd;
      gqdd_ = g.qdd;
      gq_.noalias() += data_.dtau_dq.transpose() * g.tau;
      gqd_.noalias() += data_.dtau_dqd.transpose() * g.tau;
      gqdd_.noalias() += data_.dtau_dqdd.transpose() * g.tau;
      for (std::size_t w = 0; w < indices.size(); ++w) {
        const auto gw = g.wrench.col(static_cast<Eigen::Index>(w));
        gq_.noalias() += data_.dwrench_dq[w].transpose() * gw;
        gqd_.noalias() += data_.dwrench_dqd[w].transpose() * gw;
        gqdd_.noalias() += data_.dwrench_dqdd[w].transpose() * gw;
      }
      // The same gradient in the sample's spline coordinates, for the partitioned Hessian.
      auto basis = costBasis_.col(k);
      basis.head(J) += factor * gq_;
      basis.segment(J, J) += factor / tf * gqd_;
      basis.segment(2 * J, J) += factor / (tf * tf) * gqdd_;
      const int first = samples_.first[k];
      for (int i = 0; i < J; ++i)
        for (int r = 0; r <= p; ++r) {
          const int col = boundary_.freeIndex(i, first + r);
          if (col < 0) continue;
          grad[col] += factor * (gq_[i] * basisAt(samples_.N[0], k, r) +
                                 gqd_[i] * basisAt(samples_.N[1], k, r) / tf +
                                 gqdd_[i] * basisAt(samples_.N[2], k, r) / (tf * tf));
        }
      if (finalTimeIndex_ >= 0) {
        // At fixed τ: dt/dt_f = τ, dq̇/dt_f = -q̇/t_f, dq̈/dt_f = -2 q̈/t_f.
        const double chain =
            g.t * samples_.taus[k] - gqd_.dot(qd_) / tf - 2.0 * gqdd_.dot(qdd_) / tf;
        const double dtf = (running ? weights_[k] * value : 0.0) + factor * chain;
        grad[finalTimeIndex_] += dtf;
        basis[3 * J] += dtf;
      }
    }
  }

  grad *= objectiveScale_;
  costBasis_ *= objectiveScale_;
  const auto& lim = spec_.limits;
  for (std::size_t e = 0; e < entries_.size(); ++e) {
    const Row& w = rows_[structure_[e].row];
    const Entry& en = entries_[e];
    const int k = w.sample;
    double v = 0.0;
    switch (w.kind) {
      case RowKind::Position:
        v = basisAt(samples_.N[0], k, en.r);
        break;
      case RowKind::Velocity:
        v = en.r < 0 ? -stateQd_(w.joint, k) / tf : basisAt(samples_.N[1], k, en.r) / tf;
        v /= lim.velocity[w.joint];
        break;
      case RowKind::Torque: {
        const auto& d = dtau_[k];
        if (en.r < 0) {
          v = -(d.middleCols(J, J).row(w.joint).dot(stateQd_.col(k)) +
                2.0 * d.rightCols(J).row(w.joint).dot(stateQdd_.col(k))) /
              tf;
        } else {
          const int j = en.joint;
          v = d(w.joint, j) * basisAt(samples_.N[0], k, en.r) +
              d(w.joint, J + j) * basisAt(samples_.N[1], k, en.r) / tf +
              d(w.joint, 2 * J + j) * basisAt(samples_.N[2], k, en.r) / (tf * tf);
        }
        v /= lim.effort[w.joint];
        break;
      }
      case RowKind::VelocityHull: {
        const double scale = 1.0 / (tf * lim.velocity[w.joint]);
        v = en.r < 0 ? -hodograph_.row(k).dot(D_.row(w.joint)) * scale / tf
                     : hodograph_.coeff(k, en.r) * scale;
        break;
      }
    }
    jacValues[static_cast<Eigen::Index>(e)] = v;
  }
  derivativeX_ = x;
  derivativesCurrent_ = true;
}

void PointToPointProblem::finiteDifferenceDerivatives(const Eigen::VectorXd& x,
                                                      Eigen::Ref<Eigen::VectorXd> grad,
                                                      Eigen::Ref<Eigen::VectorXd> jacValues) {
  const int m = numConstraints();
  fdPlus_.resize(m);
  fdMinus_.resize(m);
  Eigen::VectorXd xp = x;
  std::vector<std::vector<int>> byColumn(numVariables_);
  for (std::size_t e = 0; e < structure_.size(); ++e)
    byColumn[structure_[e].col].push_back(static_cast<int>(e));
  for (int v = 0; v < numVariables_; ++v) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[v]));
    double fp = 0.0;
    double fm = 0.0;
    xp[v] = x[v] + h;
    computeValues(xp, fp, fdPlus_);
    xp[v] = x[v] - h;
    computeValues(xp, fm, fdMinus_);
    xp[v] = x[v];
    grad[v] = (fp - fm) / (2 * h);
    for (const int e : byColumn[v])
      jacValues[e] = (fdPlus_[structure_[e].row] - fdMinus_[structure_[e].row]) / (2 * h);
  }
}

void PointToPointProblem::setInitialGuess(const Eigen::VectorXd& x0) {
  if (x0.size() != numVariables_)
    throw InputError("initial guess has " + std::to_string(x0.size()) + " entries, expected " +
                     std::to_string(numVariables_));
  x0_ = x0;
}

Eigen::VectorXd PointToPointProblem::initialVariables() const {
  const int J = model_.nq();
  const int s = static_cast<int>(spec_.supports.size());
  Eigen::MatrixXd points(J, s);
  Eigen::VectorXd times(s);
  for (int i = 0; i < s; ++i) {
    points.col(i) = spec_.supports[i].q;
    times[i] = spec_.supports[i].time;
  }
  const auto guess =
      spline::interpolateInitialGuess(basis_, spec_.start, spec_.goal, points, times);
  Eigen::VectorXd x(numVariables_);
  x.head(boundary_.numFree()) = boundary_.restrict(guess.controlPoints);
  if (spec_.trajectory.initialPerturbation > 0.0) {
    std::mt19937 rng(spec_.trajectory.seed);
    std::normal_distribution<double> noise(0.0, spec_.trajectory.initialPerturbation);
    for (int v = 0; v < boundary_.numFree(); ++v) {
      const int joint = boundary_.index(v).joint;
      x[v] = std::clamp(x[v] + noise(rng), spec_.limits.lower[joint], spec_.limits.upper[joint]);
    }
  }
  if (finalTimeIndex_ >= 0) x[finalTimeIndex_] = spec_.trajectory.finalTime.value;
  return x;
}

spline::JointTrajectory PointToPointProblem::trajectory(const Eigen::VectorXd& x) const {
  if (x.size() != numVariables_) throw InputError("point-to-point problem: x has the wrong size");
  return spline::JointTrajectory(basis_, boundary_.expand(x.head(boundary_.numFree())),
                                 finalTime(x));
}

Eigen::VectorXd PointToPointProblem::variables(const spline::JointTrajectory& trajectory) const {
  Eigen::VectorXd x(numVariables_);
  x.head(boundary_.numFree()) = boundary_.restrict(trajectory.controlPoints());
  if (finalTimeIndex_ >= 0) x[finalTimeIndex_] = trajectory.finalTime();
  return x;
}

}  // namespace pemo::tasks
