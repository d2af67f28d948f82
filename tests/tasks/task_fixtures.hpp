#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "pemo/tasks/task.hpp"

namespace pemo::tasks {
class PointToPointProblem;
}

namespace pemo::test {

/// Path of an example problem file, e.g. "humanoid_arm/joint_load.yaml".
std::string examplePath(const std::string& relative);

/// The example task with `overrides` applied.
tasks::Task exampleTask(const std::string& relative,
                        const std::vector<std::string>& overrides = {});

/// The task of any problem file, plugins from the build tree only.
tasks::Task taskFromFile(const std::string& path, const std::vector<std::string>& overrides = {});

/// The lower-triangle Hessian of `problem` at (x, objFactor, lambda) as a dense symmetric matrix.
Eigen::MatrixXd denseHessian(tasks::PointToPointProblem& problem, const Eigen::VectorXd& x,
                             double objFactor, const Eigen::VectorXd& lambda);
/// ∇ of objFactor f + λᵀc from the exact first derivatives.
Eigen::VectorXd lagrangianGradient(tasks::PointToPointProblem& problem, const Eigen::VectorXd& x,
                                   double objFactor, const Eigen::VectorXd& lambda);
/// Central differences (step 1e-6 max(1, |x_v|)) of lagrangianGradient(): the reference for a
/// Hessian.
Eigen::MatrixXd differencedHessian(tasks::PointToPointProblem& problem, const Eigen::VectorXd& x,
                                   double objFactor, const Eigen::VectorXd& lambda);

}  // namespace pemo::test
