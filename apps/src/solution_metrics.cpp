#include "solution_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "pemo/core/error.hpp"

namespace pemo::app {
namespace {

double normalizedPeak(const Eigen::MatrixXd& values, int joint, double limit) {
  if (!std::isfinite(limit) || limit <= 0.0) return 0.0;
  return values.row(joint).cwiseAbs().maxCoeff() / limit;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

double SolutionMetrics::peakMotor() const {
  return std::max(peakTorque.size() ? peakTorque.maxCoeff() : 0.0,
                  peakVelocity.size() ? peakVelocity.maxCoeff() : 0.0);
}

int SolutionMetrics::activeTorqueCount() const {
  return static_cast<int>((peakTorque.array() >= kActiveFraction).count());
}

std::string SolutionMetrics::activeLimits() const {
  std::string text;
  const auto add = [&](const char* kind, const Eigen::VectorXd& peaks) {
    std::vector<std::string> names;
    for (Eigen::Index j = 0; j < peaks.size(); ++j)
      if (peaks(j) >= kActiveFraction) names.push_back(joints[static_cast<std::size_t>(j)]);
    if (!names.empty())
      text += (text.empty() ? "" : "; ") + std::string(kind) + ": " + joinNames(names);
  };
  add("torque", peakTorque);
  add("velocity", peakVelocity);
  add("position", positionReach);
  return text.empty() ? "none" : text;
}

SolutionMetrics solutionMetrics(const tasks::SolutionSamples& samples,
                                const std::vector<std::string>& joints,
                                const tasks::LimitSet& limits, int wrenchIndex) {
  const int nj = static_cast<int>(joints.size());
  const int m = samples.numPoints();
  if (samples.q.rows() != nj || samples.tau.rows() != nj || samples.qd.rows() != nj ||
      limits.effort.size() != nj || limits.velocity.size() != nj || limits.lower.size() != nj ||
      limits.upper.size() != nj || static_cast<int>(samples.wrench.size()) != nj || m < 2 ||
      wrenchIndex < 0 || wrenchIndex >= nj)
    throw InputError("solution metrics: samples, joints and limits do not match");

  SolutionMetrics out;
  out.joints = joints;
  out.peakTorque.resize(nj);
  out.peakVelocity.resize(nj);
  out.positionReach.setZero(nj);
  const double tf = samples.t(m - 1);
  for (int j = 0; j < nj; ++j) {
    out.peakTorque(j) = normalizedPeak(samples.tau, j, limits.effort(j));
    out.peakVelocity(j) = normalizedPeak(samples.qd, j, limits.velocity(j));
    const double range = limits.upper(j) - limits.lower(j);
    if (!std::isfinite(range) || range <= 0.0) continue;
    double closest = range;
    for (int k = 0; k < m; ++k) {
      if (samples.t(k) < 0.02 * tf || samples.t(k) > 0.98 * tf) continue;
      const double q = samples.q(j, k);
      closest = std::min({closest, q - limits.lower(j), limits.upper(j) - q});
    }
    out.positionReach(j) = 1.0 - closest / range;
  }

  out.wrenchJoint = joints[static_cast<std::size_t>(wrenchIndex)];
  const auto& w = samples.wrench[static_cast<std::size_t>(wrenchIndex)];
  out.peakForce = w.topRows<3>().colwise().norm().maxCoeff();
  out.peakMoment = w.bottomRows<3>().colwise().norm().maxCoeff();

  int negative = 0, positive = 0, early = 0;
  for (int k = 1; k < m && samples.t(k) <= out.earlyFraction * tf; ++k) {
    const double step = samples.q(0, k) - samples.q(0, 0);
    ++early;
    negative += step < 0.0;
    positive += step > 0.0;
  }
  out.initialDirection = early == 0 ? 0 : negative == early ? -1 : positive == early ? 1 : 0;
  return out;
}

}  // namespace pemo::app
