#include "pemo/multibody/frame_second_derivatives.hpp"

#include <unsupported/Eigen/AutoDiff>

#include <pemo/core/error.hpp>

#include <string>
#include <vector>

#include "check.hpp"
#include "frame_motion.hpp"

// The weighted first derivatives r(y) = weight . d(quantities)/dy (frame_motion.hpp's algebra)
// are polynomials in the path's screws s_l, the frame's pose (p, R), qd and qdd; their
// q-derivatives are exact brackets: ds_l/dq_k = s_k x s_l for k at or above l on the path,
// dp/dq_k = the point Jacobian column k, dR/dq_k = [w_k]x R. Seeding those as the tangents of
// dual numbers and re-running the algebra differentiates r exactly, without the joint
// transforms (no trigonometry). Directions are q_k and qd_k of the path's joints; qdd needs
// none (r is linear in qdd, its qdd columns follow by symmetry).

namespace pemo::multibody {

namespace {

// Directions per forward-mode pass: one AVX2 register of tangents.
constexpr int kLanes = 4;
using Tangent = Eigen::Matrix<double, kLanes, 1>;
using Ad = Eigen::AutoDiffScalar<Tangent>;
using AdMotion = detail::Motion<Ad>;
using AdPoint = detail::Point<Ad>;

template <int N>
Ad weighted(const Eigen::Matrix<double, N, 1>& w, const Eigen::Matrix<Ad, N, 1>& x) {
  Ad r(0.0, Tangent::Zero());
  for (int i = 0; i < N; ++i) r += w[i] * x[i];
  return r;
}

template <int N>
void lift(const Eigen::Matrix<double, N, 1>& x, Eigen::Matrix<Ad, N, 1>& out) {
  for (int i = 0; i < N; ++i) out[i] = Ad(x[i], Tangent::Zero());
}

template <int N>
void seed(const Eigen::Matrix<double, N, 1>& dx, int lane, Eigen::Matrix<Ad, N, 1>& out) {
  for (int i = 0; i < N; ++i) out[i].derivatives()[lane] = dx[i];
}

}  // namespace

struct FrameSecondDerivatives::Workspace {
  explicit Workspace(int n) : screw(n), velocity(n), acceleration(n), qd(n) {}
  template <class V>
  using Aligned = std::vector<V, Eigen::aligned_allocator<V>>;
  /// Per path position: screw, child body velocity and acceleration, qd.
  Aligned<AdMotion> screw, velocity, acceleration;
  Aligned<Ad> qd;
};

FrameSecondDerivatives::FrameSecondDerivatives(const Model& model)
    : hessian(Eigen::MatrixXd::Zero(3 * model.nq(), 3 * model.nq())),
      workspace(std::make_unique<Workspace>(model.nq())) {}
FrameSecondDerivatives::~FrameSecondDerivatives() = default;
FrameSecondDerivatives::FrameSecondDerivatives(FrameSecondDerivatives&&) noexcept = default;
FrameSecondDerivatives& FrameSecondDerivatives::operator=(FrameSecondDerivatives&&) noexcept =
    default;

namespace {

// One pass: directions [first, first + kLanes) of the 2m (q of the path's joints, then their
// qd) into their columns of H (q_k -> column k, qd_k -> column N + k), every row.
void pass(const FrameKinematics& kin, const Eigen::Ref<const Eigen::VectorXd>& qd,
          const Eigen::Ref<const Eigen::VectorXd>& qdd, const FrameWeight& weight, int first,
          FrameSecondDerivatives::Workspace& ws, Eigen::MatrixXd& H) {
  const int n = static_cast<int>(kin.jacobian.cols());
  const int m = static_cast<int>(kin.path.size());
  const int lanes = std::min(kLanes, 2 * m - first);
  const auto qLane = [&](int i) { return i - first; };       // lane of q of path position i
  const auto qdLane = [&](int i) { return m + i - first; };  // lane of its qd
  const auto inPass = [&](int lane) { return lane >= 0 && lane < lanes; };

  AdPoint p;
  lift<3>(kin.pose.translation(), p);
  AdPoint r[3];
  for (int b = 0; b < 3; ++b) lift<3>(kin.pose.linear().col(b), r[b]);
  for (int i = 0; i < m; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const int l = kin.path[u];
    lift<6>(kin.screw.col(l), ws.screw[u]);
    ws.qd[u] = Ad(qd[l], Tangent::Zero());
    if (inPass(qdLane(i))) ws.qd[u].derivatives()[qdLane(i)] = 1.0;
  }
  for (int i = 0; i < m; ++i) {
    if (!inPass(qLane(i))) continue;
    const int l = kin.path[static_cast<std::size_t>(i)];
    const Vector6d s = kin.screw.col(l);
    const Eigen::Vector3d w = s.tail<3>();
    seed<3>(kin.jacobian.col(l).head<3>(), qLane(i), p);
    for (int b = 0; b < 3; ++b) seed<3>(w.cross(kin.pose.linear().col(b)), qLane(i), r[b]);
    for (int k = i + 1; k < m; ++k) {
      const Vector6d sk = kin.screw.col(kin.path[static_cast<std::size_t>(k)]);
      seed<6>(detail::cross<double>(s, sk), qLane(i), ws.screw[static_cast<std::size_t>(k)]);
    }
  }

  AdMotion v = AdMotion::Zero(), a = AdMotion::Zero();
  for (int i = 0; i < m; ++i) {
    const auto u = static_cast<std::size_t>(i);
    detail::stepMotion<Ad>(ws.screw[u], ws.qd[u], qdd[kin.path[u]], v, a);
    ws.velocity[u] = v;
    ws.acceleration[u] = a;
  }
  const AdPoint vp = detail::atPoint(v, p);
  const bool turning = !weight.rotation.isZero(0.0);
  detail::FrameColumns<Ad> c;
  for (int i = 0; i < m; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const int l = kin.path[u];
    const AdMotion& s = ws.screw[u];
    const AdPoint jp = detail::atPoint(s, p);
    detail::frameColumns<Ad>(s, ws.velocity[u], ws.acceleration[u], v, a, p, vp, jp, c);
    AdMotion jl;
    jl << jp, s.tail<3>();
    Ad rq = weighted<3>(weight.position, jp) + weighted<6>(weight.velocity, c.dvelocity_dq) +
            weighted<6>(weight.acceleration, c.dacceleration_dq);
    if (turning) {
      const AdPoint w = s.tail<3>();
      for (int b = 0; b < 3; ++b) rq += weighted<3>(weight.rotation.col(b), w.cross(r[b]));
    }
    const Ad rqd =
        weighted<6>(weight.velocity, jl) + weighted<6>(weight.acceleration, c.dacceleration_dqd);
    const Ad rqdd = weighted<6>(weight.acceleration, jl);
    for (int lane = 0; lane < lanes; ++lane) {
      const int d = first + lane;
      const int column = d < m ? kin.path[static_cast<std::size_t>(d)]
                               : n + kin.path[static_cast<std::size_t>(d - m)];
      H(l, column) = rq.derivatives()[lane];
      H(n + l, column) = rqd.derivatives()[lane];
      H(2 * n + l, column) = rqdd.derivatives()[lane];
    }
  }
}

}  // namespace

void computeFrameSecondDerivatives(const Model& model, const FrameKinematics& kin,
                                   const Eigen::Ref<const Eigen::VectorXd>& qd,
                                   const Eigen::Ref<const Eigen::VectorXd>& qdd,
                                   const FrameWeight& weight, FrameSecondDerivatives& out) {
  const char* function = "computeFrameSecondDerivatives";
  const int n = model.nq();
  detail::checkVector(model, qd, "qd", function);
  detail::checkVector(model, qdd, "qdd", function);
  if (kin.jacobian.cols() != n || out.hessian.rows() != 3 * n || out.hessian.cols() != 3 * n ||
      !out.workspace) {
    throw InputError(std::string(function) +
                     ": FrameKinematics or FrameSecondDerivatives was made for another model "
                     "than this one of " +
                     std::to_string(n) + " joints");
  }
  Eigen::MatrixXd& H = out.hessian;
  H.setZero();
  const int m = static_cast<int>(kin.path.size());
  for (int first = 0; first < 2 * m; first += kLanes) {
    pass(kin, qd, qdd, weight, first, *out.workspace, H);
  }
  // Both triangles of the (q, qd) blocks came out, equal to rounding: average them; the qdd
  // rows (from the q and qd directions) give the qdd columns.
  for (int j = 0; j < 2 * n; ++j) {
    for (int i = j + 1; i < 2 * n; ++i) {
      const double mean = 0.5 * (H(i, j) + H(j, i));
      H(i, j) = mean;
      H(j, i) = mean;
    }
    for (int i = 2 * n; i < 3 * n; ++i) H(j, i) = H(i, j);
  }
}

}  // namespace pemo::multibody
