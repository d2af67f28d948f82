#include "pemo/tasks/verification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pemo::tasks {

double Verification::worst() const {
  return std::max({0.0, position.value, velocity.value, torque.value, acceleration.value,
                   jerk.value, workspace.value});
}

Verification verify(const SolutionSamples& s, const LimitSet& limits, double tolerance) {
  Verification v;
  v.position.kind = "position";
  v.velocity.kind = "velocity";
  v.torque.kind = "torque";
  const double lowest = -std::numeric_limits<double>::infinity();
  v.position.value = v.velocity.value = v.torque.value = lowest;
  const int J = static_cast<int>(s.q.rows());
  const int M = s.numPoints();
  v.gridPoints = M;
  // Normalized violation of each kind and joint at every grid point (rows kind * J + joint).
  Eigen::MatrixXd at = Eigen::MatrixXd::Constant(3 * J, M, lowest);
  auto consider = [&](Violation& kind, LimitKind which, double value, int m, int j) {
    if (value > kind.value) kind = {kind.kind, value, s.t[m], j};
    at(static_cast<int>(which) * J + j, m) = value;
  };
  for (int m = 0; m < M; ++m)
    for (int j = 0; j < J; ++j) {
      const double lo = limits.lower[j];
      const double up = limits.upper[j];
      if (std::isfinite(lo) && std::isfinite(up)) {
        const double range = std::max(up - lo, 1e-12);
        consider(v.position, LimitKind::Position, std::max(s.q(j, m) - up, lo - s.q(j, m)) / range,
                 m, j);
      }
      consider(v.velocity, LimitKind::Velocity, std::abs(s.qd(j, m)) / limits.velocity[j] - 1.0, m,
               j);
      consider(v.torque, LimitKind::Torque, std::abs(s.tau(j, m)) / limits.effort[j] - 1.0, m, j);
    }
  // Acceleration and jerk limits hold through the hodograph hulls: reported, never refined.
  v.acceleration = worstOverLimit("acceleration", s.qdd, limits.acceleration, s.t);
  if (s.jerk.cols() == M) v.jerk = worstOverLimit("jerk", s.jerk, limits.jerk, s.t);
  for (Violation* kind : {&v.position, &v.velocity, &v.torque, &v.acceleration, &v.jerk})
    if (kind->joint < 0) kind->value = 0.0;
  const double tf = s.t[M - 1];
  for (int r = 0; r < 3 * J; ++r)
    for (int m = 1; m + 1 < M; ++m) {
      const double value = at(r, m);
      if (value > tolerance && value >= at(r, m - 1) && value >= at(r, m + 1))
        v.violations.push_back({s.t[m] / tf, static_cast<LimitKind>(r / J), r % J});
    }
  return v;
}

Violation worstOverLimit(const char* kind, const Eigen::MatrixXd& x, const Eigen::VectorXd& limit,
                         const Eigen::VectorXd& t) {
  Violation worst{kind, -std::numeric_limits<double>::infinity(), 0.0, -1};
  for (Eigen::Index j = 0; j < std::min(x.rows(), limit.size()); ++j) {
    if (!std::isfinite(limit[j])) continue;
    for (Eigen::Index m = 0; m < x.cols(); ++m) {
      const double value = std::abs(x(j, m)) / limit[j] - 1.0;
      if (value > worst.value) worst = {kind, value, t[m], static_cast<int>(j)};
    }
  }
  return worst;
}

}  // namespace pemo::tasks
