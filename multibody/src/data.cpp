#include "pemo/multibody/data.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <string>

#include <pemo/core/error.hpp>

#include "pemo/multibody/dynamics.hpp"

namespace pemo::multibody {

namespace {

// Rotation A with A z = e. For a coordinate axis it is an exact signed permutation (so the
// recursion applies it, and the origin rotations built from it, as signed picks); any other
// axis gets the shortest rotation from z.
Eigen::Matrix3d axisFrameOf(const Eigen::Vector3d& e) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(e[i]) != 1.0 || e[(i + 1) % 3] != 0.0 || e[(i + 2) % 3] != 0.0) continue;
    // Columns (x', y', e) right-handed: x' = the next axis after i, y' = e x x'.
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    a.col(2) = e;
    a((i + 1) % 3, 0) = 1.0;
    a.col(1) = e.cross(a.col(0));
    return a;
  }
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), e).toRotationMatrix();
}

}  // namespace

Data::Data(const Model& model) {
  const int n = model.nq();
  // The recursions rely on parents coming first and on unit axes; a hand-built Model that
  // breaks either would give silently wrong dynamics.
  const std::string name = model.source.empty() ? std::string("model") : model.source;
  for (int j = 0; j < n; ++j) {
    const Joint& joint = model.joints[j];
    if (joint.parent < -1 || joint.parent >= j) {
      throw InputError(name + ": joint '" + joint.name + "': parent index " +
                       std::to_string(joint.parent) + " does not come before it");
    }
    if (!(std::abs(joint.axis.norm() - 1.0) < 1e-9)) {
      throw InputError(name + ": joint '" + joint.name + "': axis is not a unit vector");
    }
  }
  kernel = defaultKernelPath();
  tau = Eigen::VectorXd::Zero(n);
  wrench.assign(n, Vector6d::Zero());
  Qc.assign(n, Vector7d::Zero());
  massMatrix = Eigen::MatrixXd::Zero(n, n);
  nonlinear = Eigen::VectorXd::Zero(n);
  framePose.assign(n, Eigen::Isometry3d::Identity());
  jointFramePose.assign(n, Eigen::Isometry3d::Identity());
  dtau_dq = Eigen::MatrixXd::Zero(n, n);
  dtau_dqd = Eigen::MatrixXd::Zero(n, n);
  dtau_dqdd = Eigen::MatrixXd::Zero(n, n);
  sub.resize(n);
  Fn.assign(n, Matrix7Xd::Zero(7, n));
  MnFn = Matrix7Xd::Zero(7, n);
  Mn.resize(n);
  for (int j = 0; j < n; ++j) Mn[j] = subsystemMassMatrix(model, j);
  recursion.resize(n);
  std::vector<Eigen::Matrix3d> axes(n);
  for (int j = 0; j < n; ++j) axes[j] = axisFrameOf(model.joints[j].axis);
  for (int j = 0; j < n; ++j) {
    const Joint& joint = model.joints[j];
    JointConstants& k = recursion[j];
    const Eigen::Matrix3d& a = axes[j];
    const Eigen::Matrix3d ap = joint.parent < 0 ? Eigen::Matrix3d::Identity() : axes[joint.parent];
    k.axisFrame = FixedRotation(a);
    k.originRotation = FixedRotation(ap.transpose() * joint.origin.linear() * a);
    k.originOffset = ap.transpose() * joint.origin.translation();
    const Body& b = joint.body;
    const Eigen::Vector3d com = a.transpose() * b.com;
    k.mass = b.mass;
    k.mc = b.mass * com;
    // Parallel-axis theorem: the recursion takes moments about the frame origin.
    k.inertiaOrigin =
        a.transpose() * b.inertia * a +
        b.mass * (com.squaredNorm() * Eigen::Matrix3d::Identity() - com * com.transpose());
    k.rotorInertia = joint.actuator.rotorInertia;
    k.gear = joint.actuator.gearRatio;
    k.parent = joint.parent;
    k.revolute = joint.type == JointType::Revolute;
    k.atParentOrigin = k.revolute && k.originOffset == Eigen::Vector3d::Zero();
    k.parentRevolute = joint.parent < 0 || model.joints[joint.parent].type == JointType::Revolute;
    const Eigen::Matrix3d c = k.originRotation.matrix();
    for (int col = 0; col < 3; ++col) {
      for (int row = 0; row < 3; ++row) {
        k.lanes.C[col][row] = c(row, col);
        k.lanes.Ct[col][row] = c(col, row);
        k.lanes.A[col][row] = a(row, col);
        k.lanes.inertia[col][row] = k.inertiaOrigin(row, col);
      }
      k.lanes.offset[col] = k.originOffset[col];
      k.lanes.mc[col] = k.mc[col];
    }
    for (int col = 0; col < 3; ++col) {
      for (int row = 0; row < 3; ++row) {
        k.lanes.originR[col][row] = joint.origin.linear()(row, col);
        k.lanes.inertiaCom[col][row] = b.inertia(row, col);
      }
      k.lanes.originT[col] = joint.origin.translation()[col];
      k.lanes.axis[col] = joint.axis[col];
      k.lanes.com[col] = b.com[col];
    }
  }

  // Derivative pass: one node per joint; a rotor is folded into its joint's node.
  nodes.resize(n);
  rotors.resize(n);
  for (int j = 0; j < n; ++j) nodes[j].parent = model.joints[j].parent;
  ancestorOrSelf.assign(static_cast<std::size_t>(n) * n, 0);
  for (int k = 0; k < n; ++k) {
    ancestorOrSelf[k * n + k] = 1;
    for (int a = nodes[k].parent; a >= 0; a = nodes[a].parent) ancestorOrSelf[a * n + k] = 1;
  }
}

void Data::requestWrenchDerivatives(const std::vector<int>& joints) {
  const int n = static_cast<int>(tau.size());
  for (int k : joints) {
    if (k < 0 || k >= n) {
      throw InputError("requestWrenchDerivatives: joint index " + std::to_string(k) +
                       " is outside [0, " + std::to_string(n) + ")");
    }
  }
  wrenchJoints = joints;
  dwrench_dq.assign(joints.size(), Matrix6Xd::Zero(6, n));
  dwrench_dqd.assign(joints.size(), Matrix6Xd::Zero(6, n));
  dwrench_dqdd.assign(joints.size(), Matrix6Xd::Zero(6, n));
}

}  // namespace pemo::multibody
