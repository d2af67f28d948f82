// Analytic derivatives of inverse dynamics. Everything is expressed in the root frame, where a
// change dq_j moves the whole subtree of j rigidly along its motion subspace S_j. Seen from
// that moving subtree, bodies, axes and inertias stay put and only the parent's velocity and
// acceleration appear to change, by the same c_v = v_p × S_j and c_a for every body below.
// Summing the resulting force changes over a subtree needs only composite quantities
// (inertia Ic, momentum Hc, force F and the velocity-product matrix Bc), so every entry of
// dtau/dq, dtau/dqd, dtau/dqdd costs a couple of 6-vector dot products.

#include "pemo/multibody/derivatives.hpp"

#include <pemo/core/error.hpp>

#include "check.hpp"
#include "flatten.hpp"
#include "joint_motion.hpp"
#include "spatial.hpp"

namespace pemo::multibody {

namespace {

using detail::crossForce;
using detail::crossMotion;
using Eigen::Matrix3d;
using Eigen::Vector3d;

// Spatial inertia at the world origin of mass m with first moment h = m c and rotational
// inertia theta about the origin.
Matrix6d spatialInertia(double m, const Vector3d& h, const Matrix3d& theta) {
  Matrix6d inertia;
  const Matrix3d hs = detail::skew(h);
  inertia << m * Matrix3d::Identity(), -hs, hs, theta;
  return inertia;
}

// Velocity, acceleration, force and B = (v×*) I - I (v×) of one node; B is symmetric because
// (v×*) = -(v×)^T, and it is what a velocity change contributes to the force through
// both factors of v ×* (I v).
void nodeDynamics(Data::Node& node, const Vector6d& vp, const Vector6d& ap, double qd, double qdd) {
  node.v = vp + node.S * qd;
  node.a = ap + node.S * qdd + crossMotion(vp, node.S) * qd;
  node.cv = crossMotion(vp, node.S);
  node.ca = crossMotion(ap, node.S) - crossMotion(node.cv, vp);
  node.h.noalias() = node.I * node.v;
  node.f.noalias() = node.I * node.a;
  node.f += crossForce(node.v, node.h);
  // First moment h from the lower-left block h~ of I.
  const Vector3d h(node.I(5, 1), node.I(3, 2), node.I(4, 0));
  node.Bc =
      detail::velocityProductMatrix(node.I(0, 0), h, node.I.bottomRightCorner<3, 3>(), node.v);
  node.Ic = node.I;
  node.Hc = node.h;
  node.F = node.f;
}

// A rotor node: axial inertia only, I = [0 0; 0 J a a^T] with a its world axis, and a leaf.
// With that rank-one inertia every product of the generic node is a multiple of a or of
// u = w × a, so the rotor's whole contribution (its dynamics, composites and projections)
// is written out here instead of going through the 6 x 6 algebra of a body node.
void rotorDynamics(Data::Node& rotor, double inertia, const Vector3d& axis, const Vector6d& vp,
                   const Vector6d& ap, double qd, double qdd) {
  rotor.cv = crossMotion(vp, rotor.S);
  rotor.v = vp + rotor.S * qd;
  rotor.a = ap + rotor.S * qdd + rotor.cv * qd;
  rotor.ca = crossMotion(ap, rotor.S) - crossMotion(rotor.cv, vp);
  const Vector3d w = rotor.v.tail<3>();
  const Vector3d u = w.cross(axis);
  const double spin = inertia * axis.dot(w);  // axial angular momentum
  const Matrix3d jaa = inertia * axis * axis.transpose();
  // Momentum (0, spin a); force I a + v ×* h = (0, J (a . dw) a + spin u).
  rotor.h << Vector3d::Zero(), spin * axis;
  rotor.f << Vector3d::Zero(), (inertia * axis.dot(rotor.a.tail<3>())) * axis + spin * u;
  // B = (v×*) I - I (v×) has only the block w~ Θ - Θ w~ = J (u a^T + a u^T).
  rotor.I.bottomRightCorner<3, 3>() = jaa;
  const Matrix3d ua = inertia * u * axis.transpose();
  rotor.Bc.bottomRightCorner<3, 3>() = ua + ua.transpose();
  rotor.Ic = rotor.I;
  rotor.Hc = rotor.h;
  rotor.F = rotor.f;
  // Projections of the generic node with S's angular part = a (unit) and a . u = 0:
  // Y = Ic S, Z = Bc S - S ×* Hc, Dq, Dv = 2 Ic cv + Bc S + S ×* Hc (S ×* Hc = 0).
  const Vector3d cw = rotor.cv.tail<3>();
  rotor.Y << Vector3d::Zero(), inertia * axis;
  rotor.Z << Vector3d::Zero(), inertia * u;
  rotor.Dq << Vector3d::Zero(), jaa * rotor.ca.tail<3>() +
                                    inertia * (axis.dot(cw) * u + u.dot(cw) * axis) +
                                    spin * cw.cross(axis) + axis.cross(rotor.F.tail<3>());
  rotor.Dv << Vector3d::Zero(), (2.0 * inertia * axis.dot(cw)) * axis + inertia * u;
  rotor.Da = rotor.Y;
}

// Root-frame force change -> change of the wrench in a joint frame (R, p) fixed in the root.
Vector6d toJointFrame(const Eigen::Isometry3d& frame, const Vector6d& f) {
  Vector6d local;
  local.head<3>().noalias() = frame.linear().transpose() * f.head<3>();
  local.tail<3>().noalias() =
      frame.linear().transpose() * (f.tail<3>() - frame.translation().cross(f.head<3>()));
  return local;
}

}  // namespace

PEMO_FLATTEN void computeInverseDynamicsDerivatives(const Model& model, Data& data,
                                                    const Eigen::Ref<const Eigen::VectorXd>& q,
                                                    const Eigen::Ref<const Eigen::VectorXd>& qd,
                                                    const Eigen::Ref<const Eigen::VectorXd>& qdd,
                                                    const std::vector<int>& wrenchJoints) {
  const char* fn = "computeInverseDynamicsDerivatives";
  detail::checkData(model, data, fn);
  detail::checkVector(model, q, "q", fn);
  detail::checkVector(model, qd, "qd", fn);
  detail::checkVector(model, qdd, "qdd", fn);
  if (wrenchJoints != data.wrenchJoints) data.requestWrenchDerivatives(wrenchJoints);

  const int nq = model.nq();
  const int nn = static_cast<int>(data.nodes.size());
  Vector6d rootAcc;
  rootAcc << -model.gravity, Vector3d::Zero();

  // Forward pass: poses, motion subspaces, velocities, accelerations, forces per node.
  for (int j = 0; j < nq; ++j) {
    const Joint& joint = model.joints[j];
    detail::updateFramePose(model, data, j, q[j]);
    const Eigen::Isometry3d& frame = data.jointFramePose[j];
    const Eigen::Isometry3d& pose = data.framePose[j];

    const Vector3d axis = frame.linear() * joint.axis;
    const Vector3d at = frame.translation();
    Vector6d rotation;  // rotation about the axis through the joint origin
    rotation << at.cross(axis), axis;
    Data::Node& body = data.nodes[j];
    if (joint.type == JointType::Revolute) {
      body.S = rotation;
    } else {
      body.S << axis, Vector3d::Zero();
    }
    const Body& b = joint.body;
    const Vector3d com = pose * b.com;
    const Matrix3d rot = pose.linear() * b.inertia * pose.linear().transpose();
    body.I = spatialInertia(
        b.mass, b.mass * com,
        rot + b.mass * (com.squaredNorm() * Matrix3d::Identity() - com * com.transpose()));
    const Vector6d& vp = joint.parent < 0 ? Vector6d::Zero().eval() : data.nodes[joint.parent].v;
    const Vector6d& ap = joint.parent < 0 ? rootAcc : data.nodes[joint.parent].a;
    nodeDynamics(body, vp, ap, qd[j], qdd[j]);

    const int r = data.rotorNode[j];
    if (r >= 0) {
      Data::Node& rotor = data.nodes[r];
      rotor.S = rotation;
      rotorDynamics(rotor, joint.actuator.rotorInertia, axis, vp, ap, rotor.gain * qd[j],
                    rotor.gain * qdd[j]);
    }
  }

  // Backward pass: composites of every body subtree (rotors hang on their joint's parent).
  for (int j = nq - 1; j >= 0; --j) {
    const int p = model.joints[j].parent;
    if (p < 0) continue;
    Data::Node& parent = data.nodes[p];
    const Data::Node& child = data.nodes[j];
    parent.Ic += child.Ic;
    parent.Hc += child.Hc;
    parent.F += child.F;
    parent.Bc += child.Bc;
    if (data.rotorNode[j] >= 0) {  // a rotor has angular parts only
      const Data::Node& rotor = data.nodes[data.rotorNode[j]];
      parent.Ic.bottomRightCorner<3, 3>() += rotor.Ic.bottomRightCorner<3, 3>();
      parent.Hc.tail<3>() += rotor.Hc.tail<3>();
      parent.F.tail<3>() += rotor.F.tail<3>();
      parent.Bc.bottomRightCorner<3, 3>() += rotor.Bc.bottomRightCorner<3, 3>();
    }
  }

  // Body projections (rotor nodes have theirs already).
  for (int j = 0; j < nq; ++j) {
    Data::Node& n = data.nodes[j];
    n.Y.noalias() = n.Ic * n.S;
    const Vector6d sh = crossForce(n.S, n.Hc);
    n.Z.noalias() = n.Bc * n.S;
    n.Z -= sh;
    // World-frame change of F when the node's own coordinate (or its rate) moves.
    n.Dq.noalias() = n.Ic * n.ca + n.Bc * n.cv;
    n.Dq += crossForce(n.cv, n.Hc) + crossForce(n.S, n.F);
    // 2 Ic cv + Bc S + S ×* Hc, with Bc S = Z + S ×* Hc.
    n.Dv.noalias() = 2.0 * (n.Ic * n.cv);
    n.Dv += n.Z + 2.0 * sh;
    n.Da = n.Y;
  }

  // Values: tau_j = sum over the joint's nodes of gain * S . F; W_J in J's frame.
  for (int j = 0; j < nq; ++j) {
    const Data::Node& body = data.nodes[j];
    Vector6d total = body.F;
    double tau = body.S.dot(body.F);
    const int r = data.rotorNode[j];
    if (r >= 0) {
      total += data.nodes[r].F;
      tau += data.nodes[r].gain * data.nodes[r].S.dot(data.nodes[r].F);
    }
    data.tau[j] = tau;
    data.wrench[j] = toJointFrame(data.jointFramePose[j], total);
    data.Qc[j] << data.wrench[j], tau;
  }

  // dtau: node pairs. Above-or-self m of n sees n's subtree moved rigidly (pulled-back
  // change); n strictly above m sees m's subtree force change in the root frame.
  data.dtau_dq.setZero();
  data.dtau_dqd.setZero();
  data.dtau_dqdd.setZero();
  for (int n = 0; n < nn; ++n) {
    const Data::Node& a = data.nodes[n];
    for (int m = 0; m < nn; ++m) {
      const Data::Node& b = data.nodes[m];
      double tq, tv, ta;
      if (data.ancestorOrSelf[m * nn + n]) {
        tq = a.Y.dot(b.ca) + a.Z.dot(b.cv);
        tv = 2.0 * a.Y.dot(b.cv) + a.Z.dot(b.S);
        ta = a.Y.dot(b.S);
      } else if (data.ancestorOrSelf[n * nn + m]) {
        tq = a.S.dot(b.Dq);
        tv = a.S.dot(b.Dv);
        ta = a.S.dot(b.Da);
      } else {
        continue;
      }
      const double g = a.gain * b.gain;
      data.dtau_dq(a.joint, b.joint) += g * tq;
      data.dtau_dqd(a.joint, b.joint) += g * tv;
      data.dtau_dqdd(a.joint, b.joint) += g * ta;
    }
  }

  // Wrench derivatives: the subsystem of k = body subtree of k plus k's rotor.
  for (std::size_t t = 0; t < wrenchJoints.size(); ++t) {
    const int k = wrenchJoints[t];
    const int rk = data.rotorNode[k];
    Matrix6d ic = data.nodes[k].Ic;
    Matrix6d bc = data.nodes[k].Bc;
    Vector6d hc = data.nodes[k].Hc;
    if (rk >= 0) {
      ic += data.nodes[rk].Ic;
      bc += data.nodes[rk].Bc;
      hc += data.nodes[rk].Hc;
    }
    Matrix6Xd& dq = data.dwrench_dq[t];
    Matrix6Xd& dv = data.dwrench_dqd[t];
    Matrix6Xd& da = data.dwrench_dqdd[t];
    dq.setZero();
    dv.setZero();
    da.setZero();
    const Eigen::Isometry3d& frame = data.jointFramePose[k];
    for (int m = 0; m < nn; ++m) {
      const Data::Node& b = data.nodes[m];
      Vector6d cq, cv, ca;
      if (m != k && data.ancestorOrSelf[m * nn + k]) {
        // m above k: the joint frame moves with the subsystem, only the pulled-back change.
        cq.noalias() = ic * b.ca + bc * b.cv;
        cq += crossForce(b.cv, hc);
        cv.noalias() = 2.0 * (ic * b.cv) + bc * b.S;
        cv += crossForce(b.S, hc);
        ca.noalias() = ic * b.S;
      } else if (m == rk || data.ancestorOrSelf[k * nn + m]) {
        cq = b.Dq;
        cv = b.Dv;
        ca = b.Da;
      } else {
        continue;
      }
      // Root-frame changes first: a joint's body and rotor share one column.
      dq.col(b.joint) += b.gain * cq;
      dv.col(b.joint) += b.gain * cv;
      da.col(b.joint) += b.gain * ca;
    }
    for (int j = 0; j < nq; ++j) {
      dq.col(j) = toJointFrame(frame, dq.col(j));
      dv.col(j) = toJointFrame(frame, dv.col(j));
      da.col(j) = toJointFrame(frame, da.col(j));
    }
  }
}

}  // namespace pemo::multibody
