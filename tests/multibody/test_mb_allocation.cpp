// The per-sample evaluations must not touch the heap (counted by tests/support).

#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "mb_random_model.hpp"
#include "pemo/multibody/derivatives.hpp"
#include "pemo/multibody/dynamics.hpp"
#include "pemo/multibody/frame_kinematics.hpp"
#include "pemo/multibody/frame_second_derivatives.hpp"
#include "pemo/multibody/kinematics.hpp"
#include "pemo/multibody/second_derivatives.hpp"

namespace pemo::multibody::test {
namespace {

TEST(MultibodyAllocation, HotCallsDoNotAllocate) {
  std::mt19937 rng(8);
  RandomTreeOptions options;
  options.joints = 7;
  const Model model = randomModel(rng, options);
  Data data(model);
  const std::vector<int> wrenches{0, 3};
  data.requestWrenchDerivatives(wrenches);
  const Eigen::VectorXd q = randomVector(rng, 7, 2), qd = randomVector(rng, 7, 2),
                        qdd = randomVector(rng, 7, 2), lambda = randomVector(rng, 7, 1),
                        mu = randomVector(rng, 12, 1);
  SecondDerivativesData second(model);
  FrameKinematics frame(model);
  const BodyFrame tool{6, Eigen::Isometry3d(Eigen::Translation3d(0.1, 0.0, 0.2))};
  Eigen::MatrixXd hessian(7, 7);
  FrameSecondDerivatives frameSecond(model);
  FrameWeight weight;
  weight.rotation(0, 1) = weight.acceleration[2] = 1.0;
  const long before = pemo::test::heapAllocations();
  for (int i = 0; i < 3; ++i) {
    computeTorques(model, data, q, qd, qdd);
    computeInverseDynamics(model, data, q, qd, qdd);
    computeMassMatrix(model, data, q);
    computeNonlinearTerms(model, data, q, qd);
    computeForwardKinematics(model, data, q);
    computeFrameJacobian(model, data, tool, q, frame);
    computeFrameKinematics(model, data, tool, q, qd, qdd, frame);
    computeFrameKinematicsDerivatives(model, data, tool, q, qd, qdd, frame);
    computeFramePositionHessian(model, frame, Eigen::Vector3d::UnitZ(), hessian);
    computeFrameSecondDerivatives(model, frame, qd, qdd, weight, frameSecond);
    computeInverseDynamicsDerivatives(model, data, q, qd, qdd, wrenches);
    computeInverseDynamicsSecondDerivatives(model, data, second, q, qd, qdd, lambda, wrenches, mu);
  }
  const long during = pemo::test::heapAllocations() - before;
  EXPECT_EQ(during, 0);
  // The counter itself must work, or the zero above proves nothing.
  const long probe = pemo::test::heapAllocations();
  Eigen::VectorXd grown(100);
  grown.setZero();
  EXPECT_GT(pemo::test::heapAllocations(), probe);
  std::vector<int> pushed;
  pushed.push_back(1);
  EXPECT_GT(pemo::test::heapAllocations(), probe + 1);
}

}  // namespace
}  // namespace pemo::multibody::test
