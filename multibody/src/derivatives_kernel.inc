// The analytic derivative pass (derivatives.cpp says how it works), written once;
// derivatives.cpp includes it once per kernel path, each time in its own namespace. No
// include guard for that reason.

using detail::crossForce;
using detail::crossMotion;
using Eigen::Matrix3d;
using Eigen::Vector3d;

// Spatial inertia at the world origin of mass m with first moment h = m c and rotational
// inertia theta about the origin, written in place (the nodes are the hot loop's memory).
void setSpatialInertia(Matrix6d& inertia, double m, const Vector3d& h, const Matrix3d& theta) {
  const Matrix3d hs = detail::skew(h);
  inertia << m * Matrix3d::Identity(), -hs, hs, theta;
}

// Velocity, acceleration, force and B = (v×*) I - I (v×) of one body node whose Ic holds its
// own inertia I; B is symmetric because (v×*) = -(v×)^T, and it is what a velocity change
// contributes to the force through both factors of v ×* (I v).
void nodeDynamics(Data::Node& node, const Vector6d& vp, const Vector6d& ap, double qd, double qdd) {
  node.cv = crossMotion(vp, node.S);
  node.v = vp + node.S * qd;
  node.a = ap + node.S * qdd + node.cv * qd;
  node.ca = crossMotion(ap, node.S) - crossMotion(node.cv, vp);
  node.Hc.noalias() = node.Ic * node.v;
  node.F.noalias() = node.Ic * node.a;
  node.F += crossForce(node.v, node.Hc);
  // First moment h from the lower-left block h~ of I.
  const Vector3d h(node.Ic(5, 1), node.Ic(3, 2), node.Ic(4, 0));
  detail::velocityProductMatrix(node.Bc, node.Ic(0, 0), h, node.Ic.bottomRightCorner<3, 3>(),
                                node.v);
}

// A rotor of axial inertia J about the world axis a through the joint origin, turning at
// i qd relative to the parent (angular velocity w, acceleration dw): its spatial inertia is
// [0 0; 0 J a a^T], so its momentum is (0, spin a) and its force the pure moment
// J (a . dw_r) a + spin (w × a), with a . dw_r = a . dw + i qdd (a . (w × a) = 0).
void rotorDynamics(Data::RotorState& rotor, double inertia, double gear, const Vector3d& axis,
                   const Vector3d& w, const Vector3d& dw, double qd, double qdd) {
  rotor.axis = axis;
  rotor.u = w.cross(axis);
  rotor.spin = inertia * (axis.dot(w) + gear * qd);
  rotor.moment = (inertia * (axis.dot(dw) + gear * qdd)) * axis + rotor.spin * rotor.u;
}

// Adds a rotor's composites to a node's: inertia J a a^T, momentum, force and
// B = w~ Θ - Θ w~ = J (u a^T + a u^T), all in the angular blocks.
void addRotor(Matrix6d& ic, Matrix6d& bc, Vector6d& hc, const Data::RotorState& rotor,
              double inertia) {
  const Matrix3d ua = inertia * rotor.u * rotor.axis.transpose();
  ic.bottomRightCorner<3, 3>().noalias() += inertia * rotor.axis * rotor.axis.transpose();
  bc.bottomRightCorner<3, 3>() += ua + ua.transpose();
  hc.tail<3>() += rotor.spin * rotor.axis;
}

// Root-frame force change -> change of the wrench in a joint frame (R, p) fixed in the root.
Vector6d toJointFrame(const Eigen::Isometry3d& frame, const Vector6d& f) {
  Vector6d local;
  local.head<3>().noalias() = frame.linear().transpose() * f.head<3>();
  local.tail<3>().noalias() =
      frame.linear().transpose() * (f.tail<3>() - frame.translation().cross(f.head<3>()));
  return local;
}

PEMO_FLATTEN void derivativesKernel(const Model& model, Data& data,
                                    const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& qd,
                                    const Eigen::Ref<const Eigen::VectorXd>& qdd,
                                    const std::vector<int>& wrenchJoints) {
  const int nq = model.nq();
  Vector6d rootAcc;
  rootAcc << -model.gravity, Vector3d::Zero();

  // Forward pass: poses, motion subspaces, velocities, accelerations, forces per node.
  for (int j = 0; j < nq; ++j) {
    const Joint& joint = model.joints[j];
    detail::updateFramePose(model, data, j, q[j]);
    const Eigen::Isometry3d& frame = data.jointFramePose[j];
    const Eigen::Isometry3d& pose = data.framePose[j];

    const Vector3d axis = frame.linear() * joint.axis;
    Data::Node& body = data.nodes[j];
    if (joint.type == JointType::Revolute) {
      body.S << frame.translation().cross(axis), axis;  // about the axis through the origin
    } else {
      body.S << axis, Vector3d::Zero();
    }
    const Body& b = joint.body;
    const Vector3d com = pose * b.com;
    const Matrix3d rot = pose.linear() * b.inertia * pose.linear().transpose();
    setSpatialInertia(
        body.Ic, b.mass, b.mass * com,
        rot + b.mass * (com.squaredNorm() * Matrix3d::Identity() - com * com.transpose()));
    const Vector6d& vp = joint.parent < 0 ? Vector6d::Zero().eval() : data.nodes[joint.parent].v;
    const Vector6d& ap = joint.parent < 0 ? rootAcc : data.nodes[joint.parent].a;
    nodeDynamics(body, vp, ap, qd[j], qdd[j]);
    const Data::JointConstants& k = data.recursion[j];
    if (k.rotorInertia != 0.0) {
      rotorDynamics(data.rotors[j], k.rotorInertia, k.gear, axis, vp.tail<3>(), ap.tail<3>(), qd[j],
                    qdd[j]);
    }
  }

  // Backward pass: composites of every body subtree; a rotor hangs on its joint's parent.
  for (int j = nq - 1; j >= 0; --j) {
    const int p = model.joints[j].parent;
    if (p < 0) continue;
    Data::Node& parent = data.nodes[p];
    const Data::Node& child = data.nodes[j];
    parent.Ic += child.Ic;
    parent.Hc += child.Hc;
    parent.F += child.F;
    parent.Bc += child.Bc;
    const double inertia = data.recursion[j].rotorInertia;
    if (inertia != 0.0) {
      addRotor(parent.Ic, parent.Bc, parent.Hc, data.rotors[j], inertia);
      parent.F.tail<3>() += data.rotors[j].moment;
    }
  }

  // Projections of each joint's node and the diagonal of the dtau blocks. A joint's own rotor
  // is folded in here: with Y_r = (0, J a), Z_r = (0, J u), Dv_r = (0, J u) and Dq_r = 0
  // (turning an axisymmetric rotor about its axis changes nothing), it adds i Y_r, i Z_r,
  // i Dv_r to the node's projections, and on the diagonal only i^2 J to M: its own pair
  // terms in q and qd vanish (a . u = 0, a . dca = -|u|^2 = -u . cv).
  // Entries of joint pairs where neither is above the other stay zero from Data's
  // construction: no call writes them, so none clears them.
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
    data.dtau_dq(j, j) = n.Y.dot(n.ca) + n.Z.dot(n.cv);
    data.dtau_dqd(j, j) = 2.0 * n.Y.dot(n.cv) + n.Z.dot(n.S);
    data.dtau_dqdd(j, j) = n.Y.dot(n.S);

    // Values: tau_j = S . F + i a . (rotor moment); W_J in J's frame.
    const Data::JointConstants& k = data.recursion[j];
    Vector6d total = n.F;
    double tau = n.S.dot(n.F);
    if (k.rotorInertia != 0.0) {
      const Data::RotorState& r = data.rotors[j];
      const double gj = k.gear * k.rotorInertia;
      n.Y.tail<3>() += gj * r.axis;
      n.Z.tail<3>() += gj * r.u;
      n.Dv.tail<3>() += gj * r.u;
      data.dtau_dqdd(j, j) += k.gear * gj;
      total.tail<3>() += r.moment;
      tau += k.gear * r.axis.dot(r.moment);
    }
    data.tau[j] = tau;
    data.wrench[j] = toJointFrame(data.jointFramePose[j], total);
    data.Qc[j] << data.wrench[j], tau;
  }

  // dtau off the diagonal: joint pairs (k, m) with m strictly above k. Row k sees k's
  // subsystem moved rigidly by m (pulled-back change); row m sees the root-frame change of
  // k's subsystem force.
  for (int k = 0; k < nq; ++k) {
    const Data::Node& a = data.nodes[k];
    for (int m = a.parent; m >= 0; m = data.nodes[m].parent) {
      const Data::Node& b = data.nodes[m];
      data.dtau_dq(k, m) = a.Y.dot(b.ca) + a.Z.dot(b.cv);
      data.dtau_dqd(k, m) = 2.0 * a.Y.dot(b.cv) + a.Z.dot(b.S);
      const double mass = a.Y.dot(b.S);  // M is symmetric: both entries are S_m . Y_k
      data.dtau_dqdd(k, m) = mass;
      data.dtau_dq(m, k) = b.S.dot(a.Dq);
      data.dtau_dqd(m, k) = b.S.dot(a.Dv);
      data.dtau_dqdd(m, k) = mass;
    }
  }

  // Wrench derivatives: the subsystem of k = body subtree of k plus k's rotor. Columns of
  // joints above k: pulled-back change of the subsystem (the joint frame moves with it);
  // k and joints below: root-frame change, then resolved in the fixed joint frame.
  for (std::size_t t = 0; t < wrenchJoints.size(); ++t) {
    const int k = wrenchJoints[t];
    const Data::Node& nk = data.nodes[k];
    // With a rotor, the subsystem's composites are the node's plus the rotor's.
    Matrix6d icRotor, bcRotor;
    Vector6d hcRotor;
    const Matrix6d* icp = &nk.Ic;
    const Matrix6d* bcp = &nk.Bc;
    const Vector6d* hcp = &nk.Hc;
    const double inertia = data.recursion[k].rotorInertia;
    if (inertia != 0.0) {
      icRotor = nk.Ic;
      bcRotor = nk.Bc;
      hcRotor = nk.Hc;
      addRotor(icRotor, bcRotor, hcRotor, data.rotors[k], inertia);
      icp = &icRotor;
      bcp = &bcRotor;
      hcp = &hcRotor;
    }
    const Matrix6d& ic = *icp;
    const Matrix6d& bc = *bcp;
    const Vector6d& hc = *hcp;
    Matrix6Xd& dq = data.dwrench_dq[t];
    Matrix6Xd& dv = data.dwrench_dqd[t];
    Matrix6Xd& da = data.dwrench_dqdd[t];
    const Eigen::Isometry3d& frame = data.jointFramePose[k];
    for (int m = nk.parent; m >= 0; m = data.nodes[m].parent) {
      const Data::Node& b = data.nodes[m];
      Vector6d cq, cv;
      cq.noalias() = ic * b.ca + bc * b.cv;
      cq += crossForce(b.cv, hc);
      cv.noalias() = 2.0 * (ic * b.cv) + bc * b.S;
      cv += crossForce(b.S, hc);
      dq.col(m) = toJointFrame(frame, cq);
      dv.col(m) = toJointFrame(frame, cv);
      da.col(m) = toJointFrame(frame, ic * b.S);
    }
    for (int m = k; m < nq; ++m) {
      if (!data.ancestorOrSelf[k * nq + m]) continue;
      const Data::Node& b = data.nodes[m];
      dq.col(m) = toJointFrame(frame, b.Dq);
      dv.col(m) = toJointFrame(frame, b.Dv);
      da.col(m) = toJointFrame(frame, b.Y);
    }
  }
}
