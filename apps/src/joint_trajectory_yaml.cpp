#include "joint_trajectory_yaml.hpp"

#include <cmath>
#include <cstdio>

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
  // A time within 1 ns of t_f is t_f: the last regular point must not duplicate it.
  const auto whole = static_cast<Eigen::Index>(std::floor(finalTime * rate + 1e-9 * rate));
  const bool exact = std::abs(static_cast<double>(whole) / rate - finalTime) <= 1e-9;
  Eigen::VectorXd t(exact ? whole + 1 : whole + 2);
  for (Eigen::Index k = 0; k <= whole; ++k) t[k] = static_cast<double>(k) / rate;
  t[t.size() - 1] = finalTime;
  return t;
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
