#include "inverse_kinematics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "pemo/multibody/data.hpp"
#include "pemo/multibody/frame_kinematics.hpp"
#include "pose_error.hpp"

namespace pemo::tasks::detail {
namespace {

constexpr int kStarts = 40;
constexpr int kIterations = 200;
// The residual the solve drives to: far inside any tolerance, and so that the guess's pose
// error is rounding, not iteration error.
constexpr double kConverged = 1e-12;

struct Attempt {
  Eigen::VectorXd q;
  double cost;
};

class Solver {
 public:
  Solver(const multibody::Model& model, const PoseTarget& target, const Eigen::VectorXd& lower,
         const Eigen::VectorXd& upper)
      : model_(model),
        target_(target),
        frame_(targetFrame(model, target)),
        data_(model),
        kin_(model),
        lower_(lower),
        upper_(upper),
        r_(poseResidualSize(target)),
        e_(poseResidualSize(target)),
        G_(poseResidualSize(target), model.nq()) {}

  // The fit drives e = r - (0, 0, 0, 0, 0, 0, 1) to zero: the orientation's part of |e|^2 is
  // sin^2 + (1 - cos)^2 = 2 (1 - cos) of the angle, whose only minimum is at 0. Without the
  // cosine entry angle pi is a zero residual too, where most fits from random starts ended
  // (tests/tasks/test_tasks_pose_error.cpp has such a pose).
  double cost(const Eigen::VectorXd& q) {
    multibody::computeFrameJacobian(model_, data_, frame_, q, kin_);
    poseResidual(target_, kin_.pose, r_);
    e_ = r_;
    if (target_.hasOrientation) e_[6] -= 1.0;
    return 0.5 * e_.squaredNorm();
  }

  Attempt run(Eigen::VectorXd q) {
    q = q.cwiseMax(lower_).cwiseMin(upper_);
    double f = cost(q);
    double damping = 1e-3;
    for (int it = 0; it < kIterations && f > 0.5 * kConverged * kConverged; ++it) {
      poseResidualJacobian(target_, kin_, G_);
      const Eigen::VectorXd g = G_.transpose() * e_;
      Eigen::MatrixXd A = G_.transpose() * G_;
      bool improved = false;
      for (int tries = 0; tries < 12 && !improved; ++tries) {
        Eigen::MatrixXd damped = A;
        damped.diagonal().array() += damping * (1.0 + A.diagonal().array());
        const Eigen::VectorXd step = damped.ldlt().solve(-g);
        const Eigen::VectorXd trial = (q + step).cwiseMax(lower_).cwiseMin(upper_);
        const double ft = cost(trial);
        if (ft < f) {
          q = trial;
          f = ft;
          damping = std::max(damping / 3.0, 1e-12);
          improved = true;
        } else {
          damping *= 4.0;
        }
      }
      if (!improved) break;
      cost(q);  // leave kin_, r_ and e_ at q for the next Jacobian
    }
    return {q, cost(q)};
  }

  const Eigen::VectorXd& residual() const { return r_; }

 private:
  const multibody::Model& model_;
  const PoseTarget& target_;
  multibody::BodyFrame frame_;
  multibody::Data data_;
  multibody::FrameKinematics kin_;
  Eigen::VectorXd lower_, upper_;
  Eigen::VectorXd r_, e_;
  Eigen::MatrixXd G_;
};

}  // namespace

IkResult solveInverseKinematics(const multibody::Model& model, const PoseTarget& target,
                                const Eigen::VectorXd& guess, const Eigen::VectorXd& lower,
                                const Eigen::VectorXd& upper) {
  const int n = model.nq();
  Eigen::VectorXd lo = lower, up = upper;
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(lo[i])) lo[i] = -M_PI;
    if (!std::isfinite(up[i])) up[i] = M_PI;
  }
  Solver solver(model, target, lo, up);
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Attempt best{guess, std::numeric_limits<double>::infinity()};
  IkResult result;
  for (int start = 0; start < kStarts; ++start) {
    Eigen::VectorXd q0 = guess;
    if (start == 1) q0 = 0.5 * (lo + up);
    if (start > 1)
      for (int i = 0; i < n; ++i) q0[i] = lo[i] + (up[i] - lo[i]) * unit(rng);
    const Attempt a = solver.run(q0);
    if (a.cost < best.cost) best = a;
    if (best.cost <= 0.5 * kConverged * kConverged) break;
  }
  solver.cost(best.q);
  const Eigen::VectorXd& r = solver.residual();
  result.q = best.q;
  result.positionError = r.head<3>().norm();
  result.reached = true;
  for (int i = 0; i < r.size(); ++i) {
    const RowBounds bounds = poseResidualBounds(target, i);
    result.reached = result.reached && r[i] >= bounds.lower - 1e-9 && r[i] <= bounds.upper + 1e-9;
  }
  if (target.hasOrientation) {
    // The angle itself, not sin(angle) of the residual, which cannot tell 0 from pi.
    multibody::Data data(model);
    multibody::FrameKinematics kin(model);
    multibody::computeFrameJacobian(model, data, targetFrame(model, target), best.q, kin);
    result.orientationError =
        Eigen::AngleAxisd(target.rotation.transpose() * kin.pose.linear()).angle();
    result.reached =
        result.reached && result.orientationError <= target.orientationTolerance + 1e-9;
  }
  return result;
}

}  // namespace pemo::tasks::detail
