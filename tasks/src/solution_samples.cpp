#include "pemo/tasks/solution_samples.hpp"

#include <utility>

#include "pemo/core/error.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/dynamics.hpp"

namespace pemo::tasks {

SolutionSamples sampleSolution(const multibody::Model& model,
                               const spline::JointTrajectory& trajectory, int points) {
  if (points < 2) throw InputError("a solution grid needs at least 2 points");
  const double tf = trajectory.finalTime();
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(points, 0.0, tf);
  t[points - 1] = tf;
  return sampleSolutionAt(model, trajectory, t);
}

SolutionSamples sampleSolutionAt(const multibody::Model& model,
                                 const spline::JointTrajectory& trajectory,
                                 const Eigen::VectorXd& t) {
  const int J = model.nq();
  if (trajectory.numJoints() != J)
    throw InputError("trajectory has " + std::to_string(trajectory.numJoints()) +
                     " joints, model '" + model.source + "' has " + std::to_string(J));
  const auto points = t.size();
  Eigen::MatrixXd q(J, points), qd(J, points), qdd(J, points), jerk(J, points);
  for (Eigen::Index m = 0; m < points; ++m) {
    if (!(t[m] >= 0.0 && t[m] <= trajectory.finalTime()))
      throw InputError("sample time " + std::to_string(t[m]) + " s is outside [0, t_f]");
    trajectory.evaluate(t[m], q.col(m), qd.col(m), qdd.col(m));
    trajectory.derivative(t[m], 3, jerk.col(m));
  }
  SolutionSamples s = samplesWithDynamics(model, t, std::move(q), std::move(qd), std::move(qdd));
  s.jerk = std::move(jerk);
  return s;
}

SolutionSamples samplesWithDynamics(const multibody::Model& model, Eigen::VectorXd t,
                                    Eigen::MatrixXd q, Eigen::MatrixXd qd, Eigen::MatrixXd qdd) {
  const int J = model.nq();
  const auto points = t.size();
  for (const Eigen::MatrixXd* x : {&q, &qd, &qdd})
    if (x->rows() != J || x->cols() != points)
      throw InputError("motion samples are " + std::to_string(x->rows()) + " x " +
                       std::to_string(x->cols()) + ", model '" + model.source + "' needs " +
                       std::to_string(J) + " x " + std::to_string(points));
  SolutionSamples s;
  s.t = std::move(t);
  s.q = std::move(q);
  s.qd = std::move(qd);
  s.qdd = std::move(qdd);
  s.tau.resize(J, points);
  s.wrench.assign(J, Eigen::Matrix<double, 6, Eigen::Dynamic>(6, points));
  multibody::Data data(model);
  for (Eigen::Index m = 0; m < points; ++m) {
    multibody::computeInverseDynamics(model, data, s.q.col(m), s.qd.col(m), s.qdd.col(m));
    s.tau.col(m) = data.tau;
    for (int j = 0; j < J; ++j) s.wrench[j].col(m) = data.wrench[j];
  }
  return s;
}

}  // namespace pemo::tasks
