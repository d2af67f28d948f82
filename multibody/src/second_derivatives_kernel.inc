// The second-derivative sweeps (second_derivatives.cpp says what they compute), compiled once
// per kernel path through kernel_per_path.inc; no include guard for that reason.

#include "dual.inc"

template <class G, class X>
auto times(const Inertia<G>& i, const Six<X>& x) {
  return six(i.m * x.l - cross(i.h, x.a), cross(i.h, x.l) + times(i.theta, x.a));
}
template <class M, class X>
auto times(const VelocityProduct<M>& b, const Six<X>& x) {
  return six(cross(b.beta, x.a), cross(x.l, b.beta) + times(b.b22, x.a));
}

/// B = (v x*) I - I (v x) of an inertia moving with v = (u, w) (derivatives_kernel.inc).
template <class G, class M>
VelocityProduct<M> velocityProduct(const Inertia<G>& i, const Six<M>& v) {
  const Vec3<M>& u = v.l;
  const Vec3<M>& w = v.a;
  const Vec3<M> thetaW[3] = {w[2] * i.theta[1] - w[1] * i.theta[2],
                             w[0] * i.theta[2] - w[2] * i.theta[0],
                             w[1] * i.theta[0] - w[0] * i.theta[1]};
  const M hu2 = 2.0 * dot(i.h, u);
  VelocityProduct<M> b;
  b.beta = cross(i.h, w) - i.m * u;
  for (int c = 0; c < 3; ++c) {
    b.b22[c] = cross(w, i.theta[c]) - thetaW[c] - i.h[c] * u - u[c] * i.h;
    b.b22[c].e[c] = b.b22[c].e[c] + hu2;
  }
  return b;
}

/// Adds a rotor of axial inertia J: J a a^T, J (u a^T + a u^T) and spin a (angular blocks).
template <class G, class M>
void addRotor(Inertia<G>& i, VelocityProduct<M>& b, Six<M>& h, const Node<G, M>& n, double J) {
  for (int c = 0; c < 3; ++c) {
    const G ac = J * n.axis[c];
    i.theta[c] = i.theta[c] + ac * n.axis;
    b.b22[c] = b.b22[c] + ac * n.u + (J * n.u[c]) * n.axis;
  }
  h.a = h.a + n.spin * n.axis;
}

/// Whether joint j's projections read its subtree's composites (inertia, B, momentum, forces):
/// when its own weight or L is non-zero. If a joint's do, its children's do too (L_c
/// includes j's weight and L), so the composites never sum over a node that skipped its own.
bool composite(const SecondOrderWorkspace& w, const double* lambda, int j) {
  return lambda[j] != 0.0 || w.weightAbove[j];
}

/// Forward pass: poses, motion, body forces and rotors (derivatives_kernel.inc's), and the
/// ancestor sums L of the gradient. Without kQRows only what the qd entries of the
/// gradient need: no accelerations, no forces.
template <bool kQRows, class G, class M>
void forwardPass(const Model& model, const Data& data, const SecondOrderWorkspace& w,
                 const double* lambda, Node<G, M>* nodes, const G* q, const M* qd,
                 const double* qdd) {
  const Six<M> rest = zero6<M>();
  [[maybe_unused]] const Vec3<double> up{{-model.gravity[0], -model.gravity[1], -model.gravity[2]}};
  for (int j = 0; j < model.nq(); ++j) {
    const Data::JointConstants& k = data.recursion[j];
    Node<G, M>& n = nodes[j];
    Vec3<G> frame[3], origin;  // joint frame before the motion
    if (k.parent < 0) {
      for (int i = 0; i < 3; ++i) frame[i] = lift<G>(load(k.lanes.originR[i]));
      origin = lift<G>(load(k.lanes.originT));
    } else {
      const Node<G, M>& p = nodes[k.parent];
      for (int i = 0; i < 3; ++i) frame[i] = times(p.R, load(k.lanes.originR[i]));
      origin = times(p.R, load(k.lanes.originT)) + p.t;
    }
    const Vec3<double> e = load(k.lanes.axis);
    n.axis = times(frame, e);
    for (int i = 0; i < 3; ++i) n.R[i] = frame[i];
    n.t = origin;
    if (k.revolute) {
      G s, c;
      sinCos(q[j], &s, &c);
      const G oneMinusC = 1.0 - c;
      for (int i = 0; i < 3; ++i) {
        n.R[i] = c * frame[i] + s * cross(n.axis, frame[i]) + (oneMinusC * e[i]) * n.axis;
      }
      n.S = six(cross(origin, n.axis), n.axis);
    } else {
      n.t = origin + q[j] * n.axis;
      n.S = six(n.axis, zero3<G>());
    }

    const Six<M>& vp = k.parent < 0 ? rest : nodes[k.parent].v;
    n.cv = crossMotion(vp, n.S);
    n.v = vp + qd[j] * n.S;
    if (composite(w, lambda, j)) {
      // The body's inertia about the root origin: R I_c R^T + m (|c|^2 E - c c^T).
      Vec3<G> ri[3], rows[3];
      for (int i = 0; i < 3; ++i) ri[i] = times(n.R, load(k.lanes.inertiaCom[i]));
      transpose(n.R, rows);
      const Vec3<G> com = times(n.R, load(k.lanes.com)) + n.t;
      n.I.m = k.mass;
      n.I.h = k.mass * com;
      const G mc2 = dot(n.I.h, com);
      for (int i = 0; i < 3; ++i) {
        n.I.theta[i] = times(ri, rows[i]) - com[i] * n.I.h;
        n.I.theta[i].e[i] = n.I.theta[i].e[i] + mc2;
      }
      n.H = times(n.I, n.v);
      n.B = velocityProduct(n.I, n.v);
      if (k.rotorInertia != 0.0) {
        n.u = cross(vp.a, n.axis);
        n.spin = k.rotorInertia * (dot(n.axis, vp.a) + k.gear * qd[j]);
      }
    }
    if constexpr (kQRows) {
      // The root's acceleration is gravity's, upward.
      const Six<M> ap = k.parent < 0 ? Six<M>{lift<M>(up), zero3<M>()} : nodes[k.parent].a;
      n.a = ap + qdd[j] * n.S + qd[j] * n.cv;
      n.ca = crossMotion(ap, n.S) - crossMotion(n.cv, vp);
      if (w.weightAbove[j]) {  // the forces only enter Dq, which L weights
        n.F = times(n.I, n.a) + crossForce(n.v, n.H);
        if (k.rotorInertia != 0.0) {
          n.moment =
              (k.rotorInertia * (dot(n.axis, ap.a) + k.gear * qdd[j])) * n.axis + n.spin * n.u;
        }
      }
    }

    n.A = (k.parent < 0 ? zero6<G>() : nodes[k.parent].A) + lambda[j] * n.S;
    if (w.requested[j]) {
      // nu . f = mu . (f resolved in the joint frame, about its origin).
      const Vector6d& mu = w.mu[j];
      const Vec3<G> fl = times(frame, Vec3<double>{{mu[0], mu[1], mu[2]}});
      const Vec3<G> fa = times(frame, Vec3<double>{{mu[3], mu[4], mu[5]}});
      n.nu = six(fl + cross(origin, fa), fa);
      n.A = n.A + n.nu;
    }
    n.Ybar = zero6<G>();
    n.Zbar = zero6<M>();
  }
}

/// Children first: when joint j is reached its composites (body subtree and rotors below) and
/// its subtree sums are complete, so its projections Y, Z, Dq, Dv (derivatives_kernel.inc), its
/// wrench's (Yw, Zw) and its three gradient entries (top of second_derivatives.cpp) follow at
/// once, and j's part is then added to its parent. Without kQRows only the qd entries.
template <bool kQRows, class G, class M>
void backwardPass(const Model& model, const Data& data, const SecondOrderWorkspace& w,
                  const double* lambda, Node<G, M>* nodes, M* g) {
  const int nq = model.nq();
  const M zero = Scalar<M>::zero();
  for (int j = nq - 1; j >= 0; --j) {
    const Data::JointConstants& k = data.recursion[j];
    Node<G, M>& n = nodes[j];
    // Unmarked terms (markWeightedTerms) are exactly zero: the projections they would weight
    // are not formed.
    const bool above = w.weightAbove[j], below = w.weightBelow[j], own = lambda[j] != 0.0;
    const double gj = k.gear * k.rotorInertia;
    Six<G> Y = zero6<G>();
    Six<M> sh = zero6<M>(), bs = zero6<M>();
    if (own || above) {
      Y = times(n.I, n.S);
      if (k.rotorInertia != 0.0) Y.a = Y.a + gj * n.axis;
      sh = crossForce(n.S, n.H);
      bs = times(n.B, n.S);
    }
    if (own) {
      Six<M> Z = bs - sh;
      if (k.rotorInertia != 0.0) Z.a = Z.a + gj * n.u;
      n.Ybar = n.Ybar + lambda[j] * Y;
      n.Zbar = n.Zbar + lambda[j] * Z;
    }
    M gqd = zero;
    [[maybe_unused]] M gq = zero;
    [[maybe_unused]] G gqdd = Scalar<G>::zero();
    if (below) {
      gqd = 2.0 * dot(n.cv, n.Ybar) + dot(n.S, n.Zbar);
      if constexpr (kQRows) {
        gq = dot(n.ca, n.Ybar) + dot(n.cv, n.Zbar);
        gqdd = dot(n.S, n.Ybar);
      }
    }
    if (above) {
      const Six<G> L = n.A - lambda[j] * n.S;
      // Dv = 2 I cv + B S + S x* H, and the rotor's i J u.
      Six<M> Dv = 2.0 * times(n.I, n.cv) + bs + sh;
      if (k.rotorInertia != 0.0) Dv.a = Dv.a + gj * n.u;
      gqd = gqd + dot(Dv, L);
      if constexpr (kQRows) {
        const Six<M> Dq =
            times(n.I, n.ca) + times(n.B, n.cv) + crossForce(n.cv, n.H) + crossForce(n.S, n.F);
        gq = gq + dot(Dq, L);
        gqdd = gqdd + dot(Y, L);
      }
    }
    g[nq + j] = gqd;
    if constexpr (kQRows) {
      g[j] = gq;
      // Y carries i J a for the rotor's coupling to the joints above; M_jj has i^2 J instead
      // of the i J a . S_j that S_j . Ybar_j counts. A constant: it leaves the Hessian alone.
      const double reflected =
          lambda[j] * k.gear * k.rotorInertia * (k.gear - (k.revolute ? 1.0 : 0.0));
      g[2 * nq + j] = gqdd + (zero + reflected);
    }
    if (k.parent < 0) continue;

    Node<G, M>& p = nodes[k.parent];
    p.Ybar = p.Ybar + n.Ybar;
    p.Zbar = p.Zbar + n.Zbar;
    if (w.requested[j]) {
      // W_j resolves the subsystem's force (body subtree and j's rotor) in j's joint frame.
      Inertia<G> I = n.I;
      VelocityProduct<M> B = n.B;
      Six<M> H = n.H;
      if (k.rotorInertia != 0.0) addRotor(I, B, H, n, k.rotorInertia);
      p.Ybar = p.Ybar + times(I, n.nu);
      p.Zbar = p.Zbar + (times(B, n.nu) - crossForce(n.nu, H));
    }
    if (!composite(w, lambda, k.parent)) continue;
    p.I.m += n.I.m;
    p.I.h = p.I.h + n.I.h;
    p.B.beta = p.B.beta + n.B.beta;
    for (int i = 0; i < 3; ++i) {
      p.I.theta[i] = p.I.theta[i] + n.I.theta[i];
      p.B.b22[i] = p.B.b22[i] + n.B.b22[i];
    }
    p.H = p.H + n.H;
    if (k.rotorInertia != 0.0) addRotor(p.I, p.B, p.H, n, k.rotorInertia);
    if (kQRows && w.weightAbove[k.parent]) {
      p.F = p.F + n.F;
      if (k.rotorInertia != 0.0) p.F.a = p.F.a + n.moment;
    }
  }
}

template <bool kQRows, class G, class M>
PEMO_FLATTEN void sweep(const Model& model, const Data& data, const SecondOrderWorkspace& w,
                        Node<G, M>* nodes, const G* q, const M* qd, const double* qdd,
                        const double* lambda, M* g) {
  forwardPass<kQRows>(model, data, w, lambda, nodes, q, qd, qdd);
  backwardPass<kQRows>(model, data, w, lambda, nodes, g);
}

/// Inputs as Duals, direction l of this sweep along coordinate first + l where seeded.
void seed(std::vector<D>& x, const double* value, int first, bool seeded) {
  for (int j = 0; j < static_cast<int>(x.size()); ++j) {
    x[j] = constantDual<kDirections>(value[j]);
    if (seeded && j >= first && j < first + kDirections) x[j].d[j - first] = 1.0;
  }
}

/// The unit vectors of coordinates first .. first + kDirections - 1, one per lane.
void seedUnits(std::vector<DT>& x, int first) {
  for (int j = 0; j < static_cast<int>(x.size()); ++j) {
    x[j] = Scalar<DT>::zero();
    if (j >= first && j < first + kDirections) x[j].d[j - first] = 1.0;
  }
}

/// The Hessian's q columns, kDirections per sweep, and the gradient (their value part); then
/// the qd rows of its qd columns. dphi/dqd is linear and homogeneous in qd (tau and W are
/// quadratic forms in qd plus terms free of it), so its qd-qd block times e_m is dphi/dqd at
/// qd = e_m: those sweeps evaluate it at unit vectors, kDirections at once, with no value part
/// (Tangent) and no derivative arithmetic. The rest of the qd columns is the caller's to
/// mirror: the q rows from the q columns' qd rows, and the qdd rows are zero (dphi/dqdd depends
/// on q only).
void secondDerivativesKernel(const Model& model, const Data& data, SecondOrderWorkspace& w,
                             const double* q, const double* qd, const double* qdd,
                             const double* lambda, Eigen::MatrixXd& h, Eigen::VectorXd& gradient) {
  const int nq = model.nq();
  for (int first = 0; first < nq; first += kDirections) {
    seed(w.q, q, first, true);
    seed(w.qd, qd, first, false);
    sweep<true>(model, data, w, w.qNodes.data(), w.q.data(), w.qd.data(), qdd, lambda, w.g.data());
    for (int l = 0; l < kDirections && first + l < nq; ++l) {
      for (int r = 0; r < 3 * nq; ++r) h(r, first + l) = w.g[r].d[l];
    }
  }
  for (int r = 0; r < 3 * nq; ++r) gradient[r] = w.g[r].v;
  for (int first = 0; first < nq; first += kDirections) {
    seedUnits(w.qdLinear, first);
    sweep<false>(model, data, w, w.qdNodes.data(), q, w.qdLinear.data(), qdd, lambda,
                 w.gLinear.data());
    for (int l = 0; l < kDirections && first + l < nq; ++l) {
      for (int r = nq; r < 2 * nq; ++r) h(r, nq + first + l) = w.gLinear[r].d[l];
    }
  }
}
