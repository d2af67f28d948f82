#include "joint_trajectory_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <nlohmann/json.hpp>

#include "pemo/core/error.hpp"

namespace pemo::app {
namespace {

constexpr double kMaxPoints = 1e7;

// `key` carries its indentation (and the list dash of the first field of a point).
void appendList(std::string& out, const char* key, const Eigen::MatrixXd& x, Eigen::Index m) {
  out += key;
  out += ": [";
  char buffer[32];
  for (Eigen::Index j = 0; j < x.rows(); ++j) {
    std::snprintf(buffer, sizeof buffer, "%s%.17g", j ? ", " : "", x(j, m));
    out += buffer;
  }
  out += "]\n";
}

}  // namespace

Eigen::VectorXd controllerTimes(double finalTime, double rate) {
  if (!(rate > 0.0) || !std::isfinite(rate) || finalTime * rate > kMaxPoints)
    throw InputError("--rate " + std::to_string(rate) + ": expected a rate > 0 Hz giving at most " +
                     "10^7 points over t_f = " + std::to_string(finalTime) + " s");
  // Every time is a whole number of nanoseconds, the resolution of time_from_start: a point
  // written half a nanosecond from where it was evaluated would make a quintic through the
  // points bend by up to 1e-3 of the acceleration at kHz rates. t_f is rounded down, where the
  // spline is defined.
  const auto nanoseconds = [](double seconds) {
    return static_cast<double>(std::llround(seconds * 1e9));
  };
  const double last = std::floor(finalTime * 1e9);
  // The last regular point is dropped when it is within half a period of t_f: an interval of a
  // few microseconds makes any interpolation through it ill-conditioned.
  const auto whole = static_cast<Eigen::Index>(std::floor((last * 1e-9 - 0.5 / rate) * rate));
  Eigen::VectorXd t(std::max<Eigen::Index>(whole, 0) + 2);
  for (Eigen::Index k = 0; k + 1 < t.size(); ++k)
    t[k] = nanoseconds(static_cast<double>(k) / rate) * 1e-9;
  t[t.size() - 1] = last * 1e-9;
  return t;
}

Eigen::VectorXd withKnots(const Eigen::VectorXd& times, const spline::JointTrajectory& trajectory) {
  std::vector<double> all(times.data(), times.data() + times.size());
  const Eigen::VectorXd& knots = trajectory.basis().knots();
  const double tf = times[times.size() - 1];
  for (Eigen::Index i = 0; i < knots.size(); ++i) {
    const double t = std::floor(knots[i] * trajectory.finalTime() * 1e9) * 1e-9;
    if (t > 0.0 && t < tf) all.push_back(t);
  }
  std::sort(all.begin(), all.end());
  // A knot within a microsecond of a point is that point: a shorter interval only adds rounding.
  std::vector<double> kept;
  for (double t : all)
    if (kept.empty() || t - kept.back() >= 1e-6) kept.push_back(t);
  if (tf - kept.back() < 1e-6) kept.back() = tf;
  return Eigen::Map<const Eigen::VectorXd>(kept.data(), static_cast<Eigen::Index>(kept.size()));
}

std::string jointTrajectoryYaml(const tasks::SolutionSamples& samples,
                                const std::vector<std::string>& joints,
                                const std::string& comment) {
  std::string out = "# " + comment + "\n";
  out += "header:\n  stamp: {sec: 0, nanosec: 0}\n  frame_id: \"\"\njoint_names: [";
  // Double-quoted, so a name with YAML syntax in it (": ", "#") stays one string.
  for (std::size_t j = 0; j < joints.size(); ++j)
    out += (j ? ", " : "") + nlohmann::json(joints[j]).dump();
  out += "]\npoints:\n";
  for (Eigen::Index m = 0; m < samples.t.size(); ++m) {
    appendList(out, "  - positions", samples.q, m);
    appendList(out, "    velocities", samples.qd, m);
    appendList(out, "    accelerations", samples.qdd, m);
    appendList(out, "    effort", samples.tau, m);
    // builtin_interfaces/Duration: whole seconds and the nanoseconds below them.
    auto sec = static_cast<long long>(std::floor(samples.t[m]));
    auto nanosec = std::llround((samples.t[m] - static_cast<double>(sec)) * 1e9);
    if (nanosec >= 1000000000) {
      ++sec;
      nanosec -= 1000000000;
    }
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "    time_from_start: {sec: %lld, nanosec: %lld}\n", sec,
                  nanosec);
    out += buffer;
  }
  return out;
}

}  // namespace pemo::app
