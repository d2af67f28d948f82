#include "pemo/spline/boundary_map.hpp"

#include <string>
#include <utility>

#include "pemo/core/error.hpp"

namespace pemo::spline {

BoundaryMap::BoundaryMap(int numControlPoints, Eigen::VectorXd q0, Eigen::VectorXd qf,
                         bool zeroEndAcceleration, bool freeGoal)
    : numControlPoints_(numControlPoints),
      q0_(std::move(q0)),
      qf_(std::move(qf)),
      zeroEndAcceleration_(zeroEndAcceleration),
      freeGoal_(freeGoal) {
  if (q0_.size() == 0 || q0_.size() != qf_.size()) {
    throw InputError("spline: start has " + std::to_string(q0_.size()) + " joints, goal " +
                     std::to_string(qf_.size()) + " (need the same number, at least one)");
  }
  if (!q0_.allFinite() || !qf_.allFinite()) {
    throw InputError("spline: start or goal is not finite");
  }
  if (numControlPoints - 2 * numFixedPerEnd() < 1) {
    throw InputError("spline: " + std::to_string(numControlPoints) +
                     " control points leave none free: the boundary conditions fix " +
                     std::to_string(2 * numFixedPerEnd()) + " per joint" +
                     (zeroEndAcceleration_ ? " (with zero end acceleration)" : "") +
                     ", so at least " + std::to_string(2 * numFixedPerEnd() + 1) + " are needed");
  }
}

void BoundaryMap::expand(const Eigen::Ref<const Eigen::VectorXd>& x,
                         Eigen::Ref<Eigen::MatrixXd> D) const {
  if (x.size() != numFree()) {
    throw InputError("spline: " + std::to_string(x.size()) + " free variables, expected " +
                     std::to_string(numFree()));
  }
  if (D.rows() != numJoints() || D.cols() != numControlPoints_) {
    throw InputError("spline: control point matrix is " + std::to_string(D.rows()) + " x " +
                     std::to_string(D.cols()) + ", expected " + std::to_string(numJoints()) +
                     " x " + std::to_string(numControlPoints_));
  }
  const int fixed = numFixedPerEnd();
  const int free = numFreePerJoint();
  for (int joint = 0; joint < numJoints(); ++joint) {
    D.row(joint).head(fixed).setConstant(q0_[joint]);
    D.row(joint).segment(fixed, free) = x.segment(joint * free, free).transpose();
    D.row(joint).tail(numFixedAtGoal()).setConstant(qf_[joint]);
  }
}

Eigen::MatrixXd BoundaryMap::expand(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  Eigen::MatrixXd D(numJoints(), numControlPoints_);
  expand(x, D);
  return D;
}

Eigen::VectorXd BoundaryMap::restrict(const Eigen::Ref<const Eigen::MatrixXd>& D) const {
  if (D.rows() != numJoints() || D.cols() != numControlPoints_) {
    throw InputError("spline: control point matrix is " + std::to_string(D.rows()) + " x " +
                     std::to_string(D.cols()) + ", expected " + std::to_string(numJoints()) +
                     " x " + std::to_string(numControlPoints_));
  }
  const int free = numFreePerJoint();
  Eigen::VectorXd x(numFree());
  for (int joint = 0; joint < numJoints(); ++joint) {
    x.segment(joint * free, free) = D.row(joint).segment(numFixedPerEnd(), free).transpose();
  }
  return x;
}

BoundaryMap::Index BoundaryMap::index(int k) const {
  if (k < 0 || k >= numFree()) {
    throw InputError("spline: free variable " + std::to_string(k) + " outside 0.." +
                     std::to_string(numFree() - 1));
  }
  return {k / numFreePerJoint(), numFixedPerEnd() + k % numFreePerJoint()};
}

int BoundaryMap::freeIndex(int joint, int point) const {
  if (joint < 0 || joint >= numJoints() || point < 0 || point >= numControlPoints_) {
    throw InputError("spline: control point (" + std::to_string(joint) + ", " +
                     std::to_string(point) + ") outside " + std::to_string(numJoints()) + " x " +
                     std::to_string(numControlPoints_));
  }
  const int offset = point - numFixedPerEnd();
  if (offset < 0 || offset >= numFreePerJoint()) return -1;
  return joint * numFreePerJoint() + offset;
}

}  // namespace pemo::spline
