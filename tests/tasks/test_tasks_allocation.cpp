// One evaluation of the whole trajectory problem runs the dynamics, their derivatives and the
// cost plugin (and the link kinematics it reads) at every sample, and the rows of via points at
// free times: none of it may touch the heap (counted by tests/support).

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "pemo/tasks/point_to_point.hpp"
#include "task_fixtures.hpp"

namespace {

TEST(TasksAllocation, EvaluationsDoNotAllocate) {
  for (const char* hessian : {"solver.hessian=partitioned_sr1", "solver.hessian=exact"})
    for (const std::string& problem :
         {pemo::test::examplePath("humanoid_arm/joint_load.yaml"),
          pemo::test::examplePath("humanoid_arm/time_optimal.yaml"),
          pemo::test::examplePath("robots/panda_joint_load.yaml"),
          pemo::test::examplePath("robots/ur5_tool_acceleration.yaml"),
          std::string(PEMO_SOURCE_DIR) + "/tests/tasks/ur5_free_via_problem.yaml"}) {
      SCOPED_TRACE(problem + " " + hessian);
      auto task = pemo::test::taskFromFile(problem, {hessian});
      pemo::tasks::PointToPointProblem nlp(task.model, task.spec, *task.cost);
      const Eigen::VectorXd x = nlp.initialGuess();
      double f = 0.0;
      Eigen::VectorXd c(nlp.numConstraints()), grad(nlp.numVariables());
      Eigen::VectorXd jac(static_cast<Eigen::Index>(nlp.jacobianStructure().size()));
      Eigen::VectorXd hess(static_cast<Eigen::Index>(nlp.hessianStructure().size()));
      const Eigen::VectorXd lambda = Eigen::VectorXd::Constant(nlp.numConstraints(), 0.5);
      // Distinct points, so that the element matrices are updated too.
      std::vector<Eigen::VectorXd> points;
      for (int i = 0; i < 3; ++i)
        points.push_back(x + Eigen::VectorXd::Constant(x.size(), 1e-3 * i));
      nlp.evalDerivatives(x, grad, jac);  // first call may size what the cost asked for
      const long before = pemo::test::heapAllocations();
      for (int i = 0; i < 3; ++i) {
        nlp.evalValues(x, f, c);
        nlp.evalDerivatives(x, grad, jac);
        nlp.evalHessian(points[static_cast<std::size_t>(i)], 1.0, lambda, hess);
      }
      EXPECT_EQ(pemo::test::heapAllocations() - before, 0);
    }
}

}  // namespace
