#include "pemo/tasks/solution_samples.hpp"

#include "pemo/core/error.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/dynamics.hpp"

namespace pemo::tasks {

SolutionSamples sampleSolution(const multibody::Model& model,
                               const spline::JointTrajectory& trajectory, int points) {
  const int J = model.nq();
  if (trajectory.numJoints() != J)
    throw InputError("trajectory has " + std::to_string(trajectory.numJoints()) +
                     " joints, model '" + model.source + "' has " + std::to_string(J));
  if (points < 2) throw InputError("a solution grid needs at least 2 points");
  SolutionSamples s;
  const double tf = trajectory.finalTime();
  s.t = Eigen::VectorXd::LinSpaced(points, 0.0, tf);
  s.t[points - 1] = tf;
  s.q.resize(J, points);
  s.qd.resize(J, points);
  s.qdd.resize(J, points);
  s.tau.resize(J, points);
  s.wrench.assign(J, Eigen::Matrix<double, 6, Eigen::Dynamic>(6, points));
  multibody::Data data(model);
  Eigen::VectorXd q(J), qd(J), qdd(J);
  for (int m = 0; m < points; ++m) {
    trajectory.evaluate(s.t[m], q, qd, qdd);
    multibody::computeInverseDynamics(model, data, q, qd, qdd);
    s.q.col(m) = q;
    s.qd.col(m) = qd;
    s.qdd.col(m) = qdd;
    s.tau.col(m) = data.tau;
    for (int j = 0; j < J; ++j) s.wrench[j].col(m) = data.wrench[j];
  }
  return s;
}

}  // namespace pemo::tasks
