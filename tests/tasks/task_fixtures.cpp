#include "task_fixtures.hpp"

#include <algorithm>
#include <cmath>

#include "central_differences.hpp"
#include "pemo/tasks/point_to_point.hpp"

namespace pemo::test {

std::string examplePath(const std::string& relative) {
  return std::string(PEMO_EXAMPLES_DIR) + "/" + relative;
}

tasks::Task taskFromFile(const std::string& path, const std::vector<std::string>& overrides) {
  tasks::PluginSearchPaths paths;
  paths.useEnvironment = false;
  return tasks::loadTask(path, overrides, paths);
}

tasks::Task exampleTask(const std::string& relative, const std::vector<std::string>& overrides) {
  return taskFromFile(examplePath(relative), overrides);
}

Eigen::MatrixXd denseHessian(tasks::PointToPointProblem& problem, const Eigen::VectorXd& x,
                             double objFactor, const Eigen::VectorXd& lambda) {
  const auto structure = problem.hessianStructure();
  Eigen::VectorXd values(static_cast<Eigen::Index>(structure.size()));
  problem.evalHessian(x, objFactor, lambda, values);
  const int n = problem.numVariables();
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t e = 0; e < structure.size(); ++e) {
    H(structure[e].row, structure[e].col) += values[static_cast<Eigen::Index>(e)];
    if (structure[e].row != structure[e].col)
      H(structure[e].col, structure[e].row) += values[static_cast<Eigen::Index>(e)];
  }
  return H;
}

Eigen::VectorXd lagrangianGradient(tasks::PointToPointProblem& problem, const Eigen::VectorXd& x,
                                   double objFactor, const Eigen::VectorXd& lambda) {
  const auto structure = problem.jacobianStructure();
  Eigen::VectorXd grad(problem.numVariables()), jac(static_cast<Eigen::Index>(structure.size()));
  problem.evalDerivatives(x, grad, jac);
  grad *= objFactor;
  for (std::size_t e = 0; e < structure.size(); ++e)
    grad[structure[e].col] += lambda[structure[e].row] * jac[static_cast<Eigen::Index>(e)];
  return grad;
}

Eigen::MatrixXd differencedHessian(tasks::PointToPointProblem& problem, const Eigen::VectorXd& x,
                                   double objFactor, const Eigen::VectorXd& lambda) {
  return centralDifferences(
      [&](const Eigen::VectorXd& at) { return lagrangianGradient(problem, at, objFactor, lambda); },
      x, [](double xi) { return 1e-6 * std::max(1.0, std::abs(xi)); });
}

}  // namespace pemo::test
