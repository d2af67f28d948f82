#include "nlp/spline_variables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "pemo/core/error.hpp"
#include "pemo/spline/initial_guess.hpp"

namespace pemo::tasks::detail {
namespace {

Eigen::VectorXd sampleGrid(int samples, const std::vector<RefinementRow>& extra,
                           const std::vector<ViaPoint>& vias) {
  std::vector<double> taus;
  for (int k = 0; k < samples; ++k) taus.push_back(static_cast<double>(k) / (samples - 1));
  for (const auto& via : vias)
    if (!via.freeTime) taus.push_back(via.time);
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

SplineVariables::SplineVariables(const TaskSpec& spec, const std::vector<RefinementRow>& refinement)
    : spec_(spec),
      basis_(spec.trajectory.degree, spec.trajectory.controlPoints),
      boundary_(spec.trajectory.controlPoints, spec.start, spec.goal,
                spec.trajectory.zeroEndAcceleration, spec.hasGoalPose),
      samples_(spline::sampleBasis(
          basis_, sampleGrid(spec.trajectory.samples, refinement, spec.viaPoints), 2)) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const bool freeTime = spec.trajectory.finalTime.free;
  size_ = boundary_.numFree() + (freeTime ? 1 : 0);
  finalTimeIndex_ = freeTime ? boundary_.numFree() : -1;
  for (const ViaPoint& via : spec.viaPoints) viaTimeIndex_.push_back(via.freeTime ? size_++ : -1);
  lower_ = Eigen::VectorXd::Constant(size_, -kInf);
  upper_ = Eigen::VectorXd::Constant(size_, kInf);
  // A free via time between its neighbours' given times (0 and 1 at the ends), kViaTimeGap
  // away; two free neighbours keep their order by a row (the via order rows).
  const auto& vias = spec.viaPoints;
  for (std::size_t v = 0; v < vias.size(); ++v) {
    if (!vias[v].freeTime) continue;
    std::size_t before = v, after = v;
    while (before > 0 && vias[before - 1].freeTime) --before;
    while (after < vias.size() && vias[after].freeTime) ++after;
    lower_[viaTimeIndex_[v]] = (before > 0 ? vias[before - 1].time : 0.0) + kViaTimeGap;
    upper_[viaTimeIndex_[v]] = (after < vias.size() ? vias[after].time : 1.0) - kViaTimeGap;
  }
  // The position hull: the control points of q within the limits bound q for every t.
  if (spec.constraints.positionHull)
    for (int v = 0; v < boundary_.numFree(); ++v) {
      const int joint = boundary_.index(v).joint;
      lower_[v] = spec.limits.lower[joint];
      upper_[v] = spec.limits.upper[joint];
    }
  // A free goal q(t_f) = d_{n-1} stays inside the limits with or without the hull.
  if (boundary_.freeGoal())
    for (int i = 0; i < numJoints(); ++i) {
      const int v = boundary_.freeIndex(i, spec.trajectory.controlPoints - 1);
      lower_[v] = spec.limits.lower[i];
      upper_[v] = spec.limits.upper[i];
    }
  if (freeTime) {
    lower_[finalTimeIndex_] = spec.trajectory.finalTime.lower;
    upper_[finalTimeIndex_] = spec.trajectory.finalTime.upper;
  }
}

double SplineVariables::finalTime(const Eigen::VectorXd& x) const {
  return finalTimeIndex_ >= 0 ? x[finalTimeIndex_] : spec_.trajectory.finalTime.value;
}

void SplineVariables::viaTimes(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> times) const {
  for (std::size_t v = 0; v < viaTimeIndex_.size(); ++v)
    times[static_cast<Eigen::Index>(v)] =
        viaTimeIndex_[v] >= 0 ? x[viaTimeIndex_[v]] : spec_.viaPoints[v].time;
}

bool SplineVariables::uniformSample(int k) const {
  const double scaled = samples_.taus[k] * (spec_.trajectory.samples - 1);
  return std::abs(scaled - std::round(scaled)) < 1e-9;
}

std::vector<SplineVariables::SpanPair> SplineVariables::spanPairs(int k) const {
  const int J = numJoints();
  const int p = basis_.degree();
  std::vector<SpanPair> pairs;
  for (int j = 0; j < J; ++j)
    for (int r = 0; r <= p; ++r)
      for (int i = 0; i < J; ++i)
        for (int s = 0; s <= p; ++s) {
          const int a = column(j, k, r), e = column(i, k, s);
          if (a >= 0 && e >= 0 && a >= e) pairs.push_back({a, e, j, r, i, s});
        }
  return pairs;
}

void SplineVariables::expand(const Eigen::VectorXd& x, Eigen::MatrixXd& D) const {
  if (x.size() != size_)
    throw InputError("point-to-point problem: x has " + std::to_string(x.size()) +
                     " entries, expected " + std::to_string(size_));
  boundary_.expand(x.head(boundary_.numFree()), D);
}

Eigen::VectorXd SplineVariables::initial() const {
  const int J = numJoints();
  const int s = static_cast<int>(spec_.supports.size());
  Eigen::MatrixXd points(J, s);
  Eigen::VectorXd times(s);
  for (int i = 0; i < s; ++i) {
    points.col(i) = spec_.supports[i].q;
    times[i] = spec_.supports[i].time;
  }
  const auto guess =
      spline::interpolateInitialGuess(basis_, spec_.start, spec_.goal, points, times);
  Eigen::VectorXd x(size_);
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
  setInitialViaTimes(x);
  return x;
}

void SplineVariables::setInitialViaTimes(Eigen::VectorXd& x) const {
  for (std::size_t v = 0; v < viaTimeIndex_.size(); ++v)
    if (viaTimeIndex_[v] >= 0) x[viaTimeIndex_[v]] = spec_.viaPoints[v].time;
}

spline::JointTrajectory SplineVariables::trajectory(const Eigen::VectorXd& x) const {
  if (x.size() != size_) throw InputError("point-to-point problem: x has the wrong size");
  return spline::JointTrajectory(basis_, boundary_.expand(x.head(boundary_.numFree())),
                                 finalTime(x));
}

Eigen::VectorXd SplineVariables::of(const spline::JointTrajectory& trajectory) const {
  Eigen::VectorXd x(size_);
  x.head(boundary_.numFree()) = boundary_.restrict(trajectory.controlPoints());
  if (finalTimeIndex_ >= 0) x[finalTimeIndex_] = trajectory.finalTime();
  setInitialViaTimes(x);
  return x;
}

}  // namespace pemo::tasks::detail
