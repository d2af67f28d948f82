#include <gtest/gtest.h>

#include <set>

#include "pemo/core/error.hpp"
#include "pemo/spline/boundary_map.hpp"
#include "pemo/spline/joint_trajectory.hpp"
#include "spline_test_support.hpp"

namespace pemo::spline {
namespace {

const Eigen::Vector3d kStart(-0.785, 0.0, 0.0);
const Eigen::Vector3d kGoal(0.785, 0.0, 0.785);

TEST(SplineBoundary, SizesAndIndexMapAreConsistent) {
  for (bool zeroAcceleration : {false, true}) {
    const BoundaryMap map(20, kStart, kGoal, zeroAcceleration);
    const int fixed = zeroAcceleration ? 3 : 2;
    EXPECT_EQ(map.numFixedPerEnd(), fixed);
    EXPECT_EQ(map.numFreePerJoint(), 20 - 2 * fixed);
    EXPECT_EQ(map.numFree(), 3 * (20 - 2 * fixed));
    std::set<std::pair<int, int>> seen;
    for (int k = 0; k < map.numFree(); ++k) {
      const BoundaryMap::Index index = map.index(k);
      EXPECT_EQ(map.freeIndex(index.joint, index.point), k);
      EXPECT_GE(index.point, fixed);
      EXPECT_LT(index.point, 20 - fixed);
      seen.insert({index.joint, index.point});
      if (k > 0) {
        EXPECT_GE(index.joint, map.index(k - 1).joint);  // joint-major
      }
    }
    EXPECT_EQ(static_cast<int>(seen.size()), map.numFree());
    for (int joint = 0; joint < 3; ++joint) {
      for (int point = 0; point < fixed; ++point) {
        EXPECT_EQ(map.freeIndex(joint, point), -1);
        EXPECT_EQ(map.freeIndex(joint, 19 - point), -1);
      }
    }
  }
}

TEST(SplineBoundary, ExpandRestrictRoundTripAndFixedEntries) {
  const BoundaryMap map(12, kStart, kGoal, true);
  const Eigen::VectorXd x = test::randomMatrix(map.numFree(), 1, 4);
  const Eigen::MatrixXd D = map.expand(x);
  EXPECT_EQ(map.restrict(D), x);
  for (int k = 0; k < map.numFree(); ++k) {
    EXPECT_EQ(D(map.index(k).joint, map.index(k).point), x[k]);
  }
  for (int joint = 0; joint < 3; ++joint) {
    for (int point = 0; point < 3; ++point) {
      EXPECT_EQ(D(joint, point), kStart[joint]);
      EXPECT_EQ(D(joint, 11 - point), kGoal[joint]);
    }
  }
}

TEST(SplineBoundary, ExpandedTrajectorySatisfiesEquations8To11) {
  // Any free variables give q(0) = q0, q(t_f) = qf, q̇ = 0 at both ends, for any clamped knots;
  // with the option also q̈ = 0.
  const std::vector<BSplineBasis> bases = {
      BSplineBasis(4, 20),
      BSplineBasis(3, test::clampedKnots(3, {0.1, 0.25, 0.25, 0.5, 0.8, 0.95}))};
  for (const BSplineBasis& basis : bases) {
    for (bool zeroAcceleration : {false, true}) {
      const BoundaryMap map(basis.numControlPoints(), kStart, kGoal, zeroAcceleration);
      const JointTrajectory trajectory(basis, map.expand(test::randomMatrix(map.numFree(), 1, 9)),
                                       2.0);
      EXPECT_TRUE(trajectory.position(0.0).isApprox(kStart, 1e-15));
      EXPECT_TRUE(trajectory.position(2.0).isApprox(kGoal, 1e-15));
      EXPECT_LT(trajectory.velocity(0.0).norm(), 1e-13);
      EXPECT_LT(trajectory.velocity(2.0).norm(), 1e-13);
      const double endAcceleration =
          std::max(trajectory.acceleration(0.0).norm(), trajectory.acceleration(2.0).norm());
      if (zeroAcceleration) {
        EXPECT_LT(endAcceleration, 1e-12);
      } else {
        EXPECT_GT(endAcceleration, 1e-3);  // random free points: the option is what zeroes it
      }
      EXPECT_GT(trajectory.velocity(1.0).norm(), 1e-3);
    }
  }
}

// A free goal (a goal pose): only the start's points are fixed; every point of the goal end is
// a variable, in joint-major order, and expand/restrict/index/freeIndex agree.
TEST(SplineBoundary, FreeGoalLeavesTheGoalPointsToTheVariables) {
  for (const bool zeroAcc : {false, true}) {
    const BoundaryMap map(12, kStart, kGoal, zeroAcc, true);
    const int fixed = zeroAcc ? 3 : 2;
    EXPECT_TRUE(map.freeGoal());
    EXPECT_EQ(map.numFixedAtGoal(), 0);
    EXPECT_EQ(map.numFreePerJoint(), 12 - fixed);
    const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(map.numFree(), 1.0, 2.0);
    const Eigen::MatrixXd D = map.expand(x);
    for (int j = 0; j < 3; ++j) {
      for (int p = 0; p < fixed; ++p) EXPECT_EQ(D(j, p), kStart[j]);
      EXPECT_EQ(map.freeIndex(j, 11), (j + 1) * map.numFreePerJoint() - 1);
      EXPECT_EQ(D(j, 11), x[map.freeIndex(j, 11)]);
    }
    EXPECT_EQ(map.restrict(D), x);
    for (int k = 0; k < map.numFree(); ++k) {
      const auto idx = map.index(k);
      EXPECT_EQ(map.freeIndex(idx.joint, idx.point), k);
    }
  }
}

TEST(SplineBoundary, RejectsImpossibleRequests) {
  EXPECT_THROW(BoundaryMap(4, kStart, kGoal), InputError);
  EXPECT_NO_THROW(BoundaryMap(5, kStart, kGoal));
  EXPECT_THROW(BoundaryMap(6, kStart, kGoal, true), InputError);
  EXPECT_NO_THROW(BoundaryMap(7, kStart, kGoal, true));
  EXPECT_THROW(BoundaryMap(20, Eigen::Vector2d(0, 0), kGoal), InputError);
  EXPECT_THROW(BoundaryMap(20, Eigen::VectorXd(), Eigen::VectorXd()), InputError);
  EXPECT_THROW(BoundaryMap(20, Eigen::Vector3d(0, std::nan(""), 0), kGoal), InputError);
  const BoundaryMap map(20, kStart, kGoal);
  EXPECT_THROW(map.expand(Eigen::VectorXd::Zero(map.numFree() - 1)), InputError);
  EXPECT_THROW(map.restrict(Eigen::MatrixXd::Zero(3, 19)), InputError);
  EXPECT_THROW(map.index(map.numFree()), InputError);
  EXPECT_THROW(map.freeIndex(3, 0), InputError);
}

}  // namespace
}  // namespace pemo::spline
