// The analytic derivative pass (derivatives.cpp says how it works), written once against a
// lane layout `Lanes` (lanes_portable.hpp, lanes_avx2.hpp). derivatives.cpp compiles it once
// per layout through kernel_per_path.inc, each time in its own namespace that defines `Lanes`;
// no include guard for that reason.
//
// A spatial 6-vector (linear, angular) is a pair of lane 3-vectors. A spatial inertia
// [m E, -h~; h~, theta] is kept as (m, h, theta) and a velocity-product matrix
// [0, beta~; -beta~, B22] as (beta, B22): sums over a subtree then add 3-vectors, and a
// product with either costs a few cross products and one 3 x 3 product instead of a dense
// 6 x 6 one.

using V = Lanes::V;

struct Six {
  V l, a;
};
Six operator+(const Six& x, const Six& y) {
  return {x.l + y.l, x.a + y.a};
}
Six operator-(const Six& x, const Six& y) {
  return {x.l - y.l, x.a - y.a};
}
Six operator*(double s, const Six& x) {
  return {s * x.l, s * x.a};
}

Six load6(const double (&x)[2][4]) {
  return {Lanes::load(x[0]), Lanes::load(x[1])};
}
void store6(double (&x)[2][4], const Six& s) {
  Lanes::store(x[0], s.l);
  Lanes::store(x[1], s.a);
}
void load3(const double (&c)[3][4], V (&x)[3]) {
  for (int i = 0; i < 3; ++i) x[i] = Lanes::load(c[i]);
}
void store3(double (&c)[3][4], const V (&x)[3]) {
  for (int i = 0; i < 3; ++i) Lanes::store(c[i], x[i]);
}

double dot3(const V& x, const V& y) {
  return Lanes::sum(Lanes::mul(x, y));
}
double dot(const Six& x, const Six& y) {
  return Lanes::sum(Lanes::mul(x.l, y.l) + Lanes::mul(x.a, y.a));
}
/// x1 . y1 + x2 . y2 with one horizontal sum.
double dot(const Six& x1, const Six& y1, const Six& x2, const Six& y2) {
  return Lanes::sum(Lanes::mul(x1.l, y1.l) + Lanes::mul(x1.a, y1.a) + Lanes::mul(x2.l, y2.l) +
                    Lanes::mul(x2.a, y2.a));
}

/// Motion cross product x × y (derivative of y carried along with velocity x).
Six crossMotion(const Six& x, const Six& y) {
  return {Lanes::cross(x.a, y.l) + Lanes::cross(x.l, y.a), Lanes::cross(x.a, y.a)};
}
/// Force cross product x ×* f = -(x×)^T f.
Six crossForce(const Six& x, const Six& f) {
  return {Lanes::cross(x.a, f.l), Lanes::cross(x.a, f.a) + Lanes::cross(x.l, f.l)};
}

struct Inertia {
  double m;
  V h, theta[3];
};
struct VelocityProduct {
  V beta, b22[3];
};
/// What a node's composites hold: inertia, velocity product and momentum.
struct Composite {
  Inertia I;
  VelocityProduct B;
  Six H;
};

Six times(const Inertia& i, const Six& x) {
  return {i.m * x.l - Lanes::cross(i.h, x.a), Lanes::cross(i.h, x.l) + Lanes::times(i.theta, x.a)};
}
Six times(const VelocityProduct& b, const Six& x) {
  return {Lanes::cross(b.beta, x.a), Lanes::cross(x.l, b.beta) + Lanes::times(b.b22, x.a)};
}

/// B = (v×*) I - I (v×) of one body, v = (u, w). With (v×*) = -(v×)^T, B is symmetric:
/// B12 = beta~ with beta = h × w - m u, and B22 = -theta w~ + w~ theta - u h^T - h u^T
/// + 2 (h.u) E, whose column i is -theta (w × e_i) + w × theta_i - h_i u - u_i h + 2 (h.u) e_i.
/// It is what a velocity change contributes to the force through both factors of v ×* (I v).
VelocityProduct velocityProduct(const Inertia& i, const Six& v) {
  const V& u = v.l;
  const V& w = v.a;
  const double wx = Lanes::lane(w, 0), wy = Lanes::lane(w, 1), wz = Lanes::lane(w, 2);
  const V thetaW[3] = {wz * i.theta[1] - wy * i.theta[2], wx * i.theta[2] - wz * i.theta[0],
                       wy * i.theta[0] - wx * i.theta[1]};
  const double hu2 = 2.0 * dot3(i.h, u);
  VelocityProduct b;
  b.beta = Lanes::cross(i.h, w) - i.m * u;
  for (int c = 0; c < 3; ++c) {
    b.b22[c] = Lanes::cross(w, i.theta[c]) - thetaW[c] - Lanes::lane(i.h, c) * u -
               Lanes::lane(u, c) * i.h + hu2 * Lanes::unit(c);
  }
  return b;
}

Composite compositeOf(const Data::Node& n) {
  Composite c;
  c.I.m = n.mass;
  c.I.h = Lanes::load(n.h);
  load3(n.theta, c.I.theta);
  c.B.beta = Lanes::load(n.beta);
  load3(n.b22, c.B.b22);
  c.H = load6(n.Hc);
  return c;
}
void storeComposite(Data::Node& n, const Composite& c) {
  n.mass = c.I.m;
  Lanes::store(n.h, c.I.h);
  store3(n.theta, c.I.theta);
  Lanes::store(n.beta, c.B.beta);
  store3(n.b22, c.B.b22);
  store6(n.Hc, c.H);
}
void add(Composite& to, const Composite& c) {
  to.I.m += c.I.m;
  to.I.h = to.I.h + c.I.h;
  to.B.beta = to.B.beta + c.B.beta;
  for (int i = 0; i < 3; ++i) {
    to.I.theta[i] = to.I.theta[i] + c.I.theta[i];
    to.B.b22[i] = to.B.b22[i] + c.B.b22[i];
  }
  to.H = to.H + c.H;
}

/// A rotor of axial inertia J about the world axis a through the joint origin, turning at
/// i qd relative to the parent (angular velocity w, acceleration dw): its spatial inertia is
/// [0 0; 0 J a a^T], so its momentum is (0, spin a) and its force the pure moment
/// J (a . dw_r) a + spin (w × a), with a . dw_r = a . dw + i qdd (a . (w × a) = 0).
void rotorDynamics(Data::RotorState& rotor, double inertia, double gear, const V& axis, const V& w,
                   const V& dw, double qd, double qdd) {
  const V u = Lanes::cross(w, axis);
  rotor.spin = inertia * (dot3(axis, w) + gear * qd);
  Lanes::store(rotor.axis, axis);
  Lanes::store(rotor.u, u);
  Lanes::store(rotor.moment, (inertia * (dot3(axis, dw) + gear * qdd)) * axis + rotor.spin * u);
}

/// Adds a rotor to composites: inertia J a a^T, B = w~ Θ - Θ w~ = J (u a^T + a u^T) and
/// momentum spin a, all in the angular blocks.
void addRotor(Composite& c, const Data::RotorState& rotor, double inertia) {
  const V a = Lanes::load(rotor.axis), u = Lanes::load(rotor.u);
  for (int i = 0; i < 3; ++i) {
    const double ai = inertia * Lanes::lane(a, i);
    c.I.theta[i] = c.I.theta[i] + ai * a;
    c.B.b22[i] = c.B.b22[i] + ai * u + (inertia * Lanes::lane(u, i)) * a;
  }
  c.H.a = c.H.a + rotor.spin * a;
}

/// Root-frame force change -> change of the wrench in node n's joint frame (fixed in the root).
Six toJointFrame(const Data::Node& n, const Six& f) {
  V rows[3];
  load3(n.frameRows, rows);
  const V origin = Lanes::load(n.frameOrigin);
  return {Lanes::times(rows, f.l), Lanes::times(rows, f.a - Lanes::cross(origin, f.l))};
}
void storeColumn(Matrix6Xd& d, int column, const Six& x) {
  Lanes::storeWrench(d.col(column).data(), x.l, x.a);
}

PEMO_FLATTEN void derivativesKernel(const Model& model, Data& data, const double* q,
                                    const double* qd, const double* qdd,
                                    const std::vector<int>& wrenchJoints) {
  const int nq = model.nq();
  const Six rest{Lanes::zero(), Lanes::zero()};
  const Six rootAcc{Lanes::make(-model.gravity), Lanes::zero()};

  // Forward pass: poses, motion subspaces, velocities, accelerations, forces per node.
  for (int j = 0; j < nq; ++j) {
    const Data::JointConstants& k = data.recursion[j];
    Data::Node& n = data.nodes[j];
    // Joint frame before the motion: the parent's link pose times the URDF origin.
    V frame[3], origin;
    load3(k.lanes.originR, frame);
    origin = Lanes::load(k.lanes.originT);
    if (k.parent >= 0) {
      const Data::Node& p = data.nodes[k.parent];
      V pr[3];
      load3(p.R, pr);
      for (int i = 0; i < 3; ++i) frame[i] = Lanes::times(pr, frame[i]);
      origin = Lanes::times(pr, origin) + Lanes::load(p.t);
    }
    const V e = Lanes::load(k.lanes.axis);
    const V axis = Lanes::times(frame, e);
    // Link pose after the motion. Rodrigues' formula moved to the root frame: the rotated
    // frame's column i is c r_i + s (axis × r_i) + (1 - c) e_i axis.
    V r[3] = {frame[0], frame[1], frame[2]};
    V t = origin;
    Six S{axis, Lanes::zero()};
    if (k.revolute) {
      double s, c;
      sinCos(q[j], &s, &c);
      for (int i = 0; i < 3; ++i) {
        r[i] = c * frame[i] + s * Lanes::cross(axis, frame[i]) +
               ((1.0 - c) * Lanes::lane(e, i)) * axis;
      }
      S = {Lanes::cross(origin, axis), axis};  // about the axis through the origin
    } else {
      t = origin + q[j] * axis;
    }
    store3(n.R, r);
    Lanes::store(n.t, t);
    V rows[3];
    Lanes::transpose(frame, rows);
    store3(n.frameRows, rows);
    Lanes::store(n.frameOrigin, origin);

    // The body's inertia about the root origin: theta = R I_c R^T + m (|c|^2 E - c c^T).
    V inertiaCom[3], ri[3], poseRows[3];
    load3(k.lanes.inertiaCom, inertiaCom);
    for (int i = 0; i < 3; ++i) ri[i] = Lanes::times(r, inertiaCom[i]);
    Lanes::transpose(r, poseRows);
    const V com = Lanes::times(r, Lanes::load(k.lanes.com)) + t;
    Inertia body;
    body.m = k.mass;
    body.h = k.mass * com;
    const double mc2 = dot3(body.h, com);
    for (int i = 0; i < 3; ++i) {
      body.theta[i] =
          Lanes::times(ri, poseRows[i]) + mc2 * Lanes::unit(i) - Lanes::lane(com, i) * body.h;
    }

    const Six vp = k.parent < 0 ? rest : load6(data.nodes[k.parent].v);
    const Six ap = k.parent < 0 ? rootAcc : load6(data.nodes[k.parent].a);
    const Six cv = crossMotion(vp, S);
    const Six v = vp + qd[j] * S;
    const Six a = ap + qdd[j] * S + qd[j] * cv;
    const Six h = times(body, v);
    store6(n.S, S);
    store6(n.v, v);
    store6(n.a, a);
    store6(n.cv, cv);
    store6(n.ca, crossMotion(ap, S) - crossMotion(cv, vp));
    store6(n.F, times(body, a) + crossForce(v, h));
    storeComposite(n, {body, velocityProduct(body, v), h});
    if (k.rotorInertia != 0.0) {
      rotorDynamics(data.rotors[j], k.rotorInertia, k.gear, axis, vp.a, ap.a, qd[j], qdd[j]);
    }
  }

  // Backward pass: composites of every body subtree; a rotor hangs on its joint's parent.
  for (int j = nq - 1; j >= 0; --j) {
    const Data::JointConstants& k = data.recursion[j];
    if (k.parent < 0) continue;
    Data::Node& parent = data.nodes[k.parent];
    const Data::Node& child = data.nodes[j];
    Composite c = compositeOf(parent);
    add(c, compositeOf(child));
    Six f = load6(parent.F) + load6(child.F);
    if (k.rotorInertia != 0.0) {
      addRotor(c, data.rotors[j], k.rotorInertia);
      f.a = f.a + Lanes::load(data.rotors[j].moment);
    }
    storeComposite(parent, c);
    store6(parent.F, f);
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
    const Composite c = compositeOf(n);
    const Six S = load6(n.S), cv = load6(n.cv), ca = load6(n.ca), F = load6(n.F);
    Six Y = times(c.I, S);
    const Six sh = crossForce(S, c.H);
    Six Z = times(c.B, S) - sh;
    // World-frame change of F when the node's own coordinate (or its rate) moves.
    const Six Dq = times(c.I, ca) + times(c.B, cv) + crossForce(cv, c.H) + crossForce(S, F);
    // 2 Ic cv + Bc S + S ×* Hc, with Bc S = Z + S ×* Hc.
    Six Dv = 2.0 * times(c.I, cv) + Z + 2.0 * sh;
    data.dtau_dq(j, j) = dot(Y, ca, Z, cv);
    data.dtau_dqd(j, j) = 2.0 * dot(Y, cv) + dot(Z, S);
    double mass = dot(Y, S);

    // Values: tau_j = S . F + i a . (rotor moment); W_J in J's frame.
    const Data::JointConstants& k = data.recursion[j];
    Six total = F;
    double tau = dot(S, F);
    if (k.rotorInertia != 0.0) {
      const Data::RotorState& r = data.rotors[j];
      const double gj = k.gear * k.rotorInertia;
      const V axis = Lanes::load(r.axis), u = Lanes::load(r.u), moment = Lanes::load(r.moment);
      Y.a = Y.a + gj * axis;
      Z.a = Z.a + gj * u;
      Dv.a = Dv.a + gj * u;
      mass += k.gear * gj;
      total.a = total.a + moment;
      tau += k.gear * dot3(axis, moment);
    }
    data.dtau_dqdd(j, j) = mass;
    store6(n.Y, Y);
    store6(n.Z, Z);
    store6(n.Dq, Dq);
    store6(n.Dv, Dv);
    data.tau[j] = tau;
    const Six w = toJointFrame(n, total);
    Lanes::storeWrench(data.wrench[j].data(), w.l, w.a);
    data.Qc[j] << data.wrench[j], tau;
  }

  // dtau off the diagonal: joint pairs (k, m) with m strictly above k. Row k sees k's
  // subsystem moved rigidly by m (pulled-back change); row m sees the root-frame change of
  // k's subsystem force.
  for (int k = 0; k < nq; ++k) {
    const Data::Node& a = data.nodes[k];
    const Six Y = load6(a.Y), Z = load6(a.Z), Dq = load6(a.Dq), Dv = load6(a.Dv);
    for (int m = a.parent; m >= 0; m = data.nodes[m].parent) {
      const Data::Node& b = data.nodes[m];
      const Six S = load6(b.S), cv = load6(b.cv), ca = load6(b.ca);
      data.dtau_dq(k, m) = dot(Y, ca, Z, cv);
      data.dtau_dqd(k, m) = dot(2.0 * Y, cv, Z, S);
      const double mass = dot(Y, S);  // M is symmetric: both entries are S_m . Y_k
      data.dtau_dqdd(k, m) = mass;
      data.dtau_dq(m, k) = dot(S, Dq);
      data.dtau_dqd(m, k) = dot(S, Dv);
      data.dtau_dqdd(m, k) = mass;
    }
  }

  // Wrench derivatives: the subsystem of k = body subtree of k plus k's rotor. Columns of
  // joints above k: pulled-back change of the subsystem (the joint frame moves with it);
  // k and joints below: root-frame change, then resolved in the fixed joint frame.
  for (std::size_t w = 0; w < wrenchJoints.size(); ++w) {
    const int k = wrenchJoints[w];
    const Data::Node& nk = data.nodes[k];
    Composite c = compositeOf(nk);
    const double inertia = data.recursion[k].rotorInertia;
    if (inertia != 0.0) addRotor(c, data.rotors[k], inertia);
    Matrix6Xd& dq = data.dwrench_dq[w];
    Matrix6Xd& dv = data.dwrench_dqd[w];
    Matrix6Xd& da = data.dwrench_dqdd[w];
    for (int m = nk.parent; m >= 0; m = data.nodes[m].parent) {
      const Data::Node& b = data.nodes[m];
      const Six S = load6(b.S), cv = load6(b.cv), ca = load6(b.ca);
      storeColumn(dq, m, toJointFrame(nk, times(c.I, ca) + times(c.B, cv) + crossForce(cv, c.H)));
      storeColumn(dv, m,
                  toJointFrame(nk, 2.0 * times(c.I, cv) + times(c.B, S) + crossForce(S, c.H)));
      storeColumn(da, m, toJointFrame(nk, times(c.I, S)));
    }
    for (int m = k; m < nq; ++m) {
      if (!data.ancestorOrSelf[k * nq + m]) continue;
      const Data::Node& b = data.nodes[m];
      storeColumn(dq, m, toJointFrame(nk, load6(b.Dq)));
      storeColumn(dv, m, toJointFrame(nk, load6(b.Dv)));
      storeColumn(da, m, toJointFrame(nk, load6(b.Y)));
    }
  }
}
