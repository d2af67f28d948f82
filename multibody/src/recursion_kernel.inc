// The inverse-dynamics recursion, written once against a lane layout `Lanes` (see
// lanes_portable.hpp, lanes_avx2.hpp). dynamics.cpp compiles it once per layout through
// kernel_per_path.inc, each time in its own namespace that defines `Lanes`; no include guard for
// that reason.
//
// Forward pass: y_n = T_np y_p + e7 qd_n and its time derivative, in structured form as
// absolute angular velocity and accelerations of the subsystem frame, and the per-subsystem
// Q_n^c = M_n ydd_n + G_n yd_n - Q_n (eq. 4), left in data.sub[n] (axis frame). The origin
// velocity is not needed: the body terms use the absolute acceleration a, which the parent's
// (a, w, dw) give directly. Backward pass: the sum of eq. (5), children first,
// _pQ^c += T_np^T _nQ^c; when subsystem n is reached its sum is complete, so tau_n and
// (withWrenches) W_n are read off right there. qdd == nullptr means zero accelerations.
template <bool withWrenches>
PEMO_FLATTEN void inverseDynamicsKernel(const Model& model, Data& data, const double* q,
                                        const double* qd, const double* qdd) {
  using V = Lanes::V;
  const int nq = model.nq();
  // The sines do not depend on the recursion; computing them first keeps them out of the
  // parent-to-child dependency chain.
  for (int n = 0; n < nq; ++n) {
    Data::Subsystem& s = data.sub[n];
    if (data.recursion[n].revolute) {
      sinCos(q[n], &s.s, &s.c);
    } else {
      s.c = 1.0;
      s.s = 0.0;
    }
  }
  // Gravity enters as an upward acceleration of the root.
  const V rootAcc = Lanes::make(-model.gravity);
  for (int n = 0; n < nq; ++n) {
    const Data::JointConstants& k = data.recursion[n];
    Data::Subsystem& s = data.sub[n];
    const Lanes::Turn t = Lanes::turnOf(s.c, s.s);
    const double qdn = qd[n];
    const double qddn = qdd ? qdd[n] : 0.0;
    V r = Lanes::offset(k);
    if (!k.revolute) r = r + q[n] * Lanes::originAxis(k);
    Lanes::store(s.r, r);

    // Guidance motion (wF) of the parent at this origin, and its accelerations.
    V wF, dwF, a0;
    if (k.parent < 0) {
      wF = Lanes::zero();
      dwF = Lanes::zero();
      a0 = Lanes::unturn(t, Lanes::toChild(k, rootAcc));
    } else {
      const Data::Subsystem& p = data.sub[k.parent];
      const V pw = Lanes::load(p.w), pdw = Lanes::load(p.dw);
      V pa = Lanes::load(p.a);
      wF = Lanes::unturn(t, Lanes::toChild(k, pw));
      dwF = Lanes::unturn(t, Lanes::toChild(k, pdw));
      if (!k.atParentOrigin) pa = pa + Lanes::cross(pdw, r) + Lanes::cross(pw, Lanes::cross(pw, r));
      a0 = Lanes::unturn(t, Lanes::toChild(k, pa));
    }
    const V wFxE = Lanes::crossZ(wF);
    V w = wF, dw = dwF, a = a0;
    if (k.revolute) {
      w = Lanes::plusAxial(w, qdn);
      dw = Lanes::plusAxial(dw + qdn * wFxE, qddn);
    } else {
      a = Lanes::plusAxial(a + (2.0 * qdn) * wFxE, qddn);
    }

    // Rigid body: d/dt of momentum about the moving origin, projected on (v0, wF, qd_n).
    const V mc = Lanes::mc(k);
    const V f = k.mass * a + Lanes::cross(dw, mc) + Lanes::cross(w, Lanes::cross(w, mc));
    V m = Lanes::inertia(k, dw) + Lanes::cross(w, Lanes::inertia(k, w)) + Lanes::cross(mc, a);
    double tau = k.revolute ? Lanes::z(m) : Lanes::z(f);

    // Rotor on the parent: angular momentum J_r (e.wF + i qd) e, carried along at wF.
    if (k.rotorInertia != 0.0) {
      const double spin = Lanes::z(wF) + k.gear * qdn;
      const V mr = Lanes::plusAxial((k.rotorInertia * spin) * wFxE,
                                    k.rotorInertia * (Lanes::z(dwF) + k.gear * qddn));
      m = m + mr;
      tau += k.gear * Lanes::z(mr);
    }
    Lanes::store(s.w, w);
    Lanes::store(s.dw, dw);
    Lanes::store(s.a, a);
    Lanes::store(s.f, f);
    Lanes::store(s.m, m);
    s.tau = tau;
  }

  for (int n = nq - 1; n >= 0; --n) {
    const Data::JointConstants& k = data.recursion[n];
    const Data::Subsystem& s = data.sub[n];
    data.tau[n] = s.tau;
    // The accumulated wrench in the joint's axis frame before its motion; the joint motion
    // Rz(q) is shared by both uses below.
    const Lanes::Turn t = Lanes::turnOf(s.c, s.s);
    const V f = Lanes::turn(t, Lanes::load(s.f));
    const V m = Lanes::turn(t, Lanes::load(s.m));
    if constexpr (withWrenches) {
      // W_J is taken about J's origin (a prismatic joint has moved K_n away from it by e q)
      // and resolved in J's frame: A maps the axis frame to it.
      Vector6d& w = data.wrench[n];
      Lanes::storeWrench(w.data(), Lanes::toJoint(k, f),
                         Lanes::toJoint(k, k.revolute ? m : m - q[n] * Lanes::crossZ(f)));
      data.Qc[n] << w, s.tau;
    }
    if (k.parent < 0) continue;
    Data::Subsystem& p = data.sub[k.parent];
    const V fp = Lanes::toParent(k, f);
    V mp = Lanes::toParent(k, m);
    if (!k.atParentOrigin) mp = mp + Lanes::cross(Lanes::load(s.r), fp);
    Lanes::store(p.f, Lanes::load(p.f) + fp);
    Lanes::store(p.m, Lanes::load(p.m) + mp);
    p.tau += k.parentRevolute ? Lanes::z(mp) : Lanes::z(fp);
  }
}
