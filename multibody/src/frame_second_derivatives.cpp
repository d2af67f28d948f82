#include "pemo/multibody/frame_second_derivatives.hpp"

#include <pemo/core/error.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "check.hpp"
#include "frame_motion.hpp"

// The weighted first derivatives r(y) = weight . d(quantities)/dy (frame_motion.hpp's algebra)
// are polynomials in the path's screws s_l, the frame's pose (p, R), qd and qdd; their
// q-derivatives are exact brackets: ds_l/dq_k = s_k x s_l for k at or above l on the path,
// dp/dq_k = the point Jacobian column k, dR/dq_k = [w_k]x R. Seeding those as the tangents of
// dual numbers (the lanes of frame_motion.hpp) and re-running the algebra differentiates r
// exactly, without the joint transforms (no trigonometry): the q columns of H, and by symmetry
// its q rows. The rest is closed-form: only the acceleration is curved in qd (quadratic), and
// it is linear in qdd.

namespace pemo::multibody {

namespace {

// Directions per forward-mode pass (lanes after the value's): a 6-joint arm in two passes.
constexpr int kDirections = 6;
constexpr int kLanes = 1 + kDirections;
using LaneMotion = detail::Motion<kLanes>;
using LanePoint = detail::Point<kLanes>;
using LaneScalar = Eigen::Matrix<double, 1, kLanes>;

}  // namespace

struct FrameSecondDerivatives::Workspace {
  explicit Workspace(int n) : screw(n), velocity(n), acceleration(n) {}
  template <class V>
  using Aligned = std::vector<V, Eigen::aligned_allocator<V>>;
  /// Per path position: screw, child body velocity and acceleration.
  Aligned<LaneMotion> screw, velocity, acceleration;
};

FrameSecondDerivatives::FrameSecondDerivatives(const Model& model)
    : hessian(Eigen::MatrixXd::Zero(3 * model.nq(), 3 * model.nq())),
      workspace(std::make_unique<Workspace>(model.nq())) {}
FrameSecondDerivatives::~FrameSecondDerivatives() = default;
FrameSecondDerivatives::FrameSecondDerivatives(FrameSecondDerivatives&&) noexcept = default;
FrameSecondDerivatives& FrameSecondDerivatives::operator=(FrameSecondDerivatives&&) noexcept =
    default;

namespace {

// One pass: directions q_k of path positions [first, first + kDirections) into their columns
// of H, every row.
void pass(const FrameKinematics& kin, const Eigen::Ref<const Eigen::VectorXd>& qd,
          const Eigen::Ref<const Eigen::VectorXd>& qdd, const FrameWeight& weight, int first,
          FrameSecondDerivatives::Workspace& ws, Eigen::MatrixXd& H) {
  const int n = static_cast<int>(kin.jacobian.cols());
  const int m = static_cast<int>(kin.path.size());
  const int count = std::min(kDirections, m - first);
  // Lane of q of path position d, or 0 if not in this pass.
  const auto lane = [&](int d) { return d >= first && d < first + count ? 1 + d - first : 0; };

  LanePoint p = LanePoint::Zero();
  p.col(0) = kin.pose.translation();
  LanePoint r[3];
  for (int b = 0; b < 3; ++b) {
    r[b].setZero();
    r[b].col(0) = kin.pose.linear().col(b);
  }
  for (int i = 0; i < m; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const int l = kin.path[u];
    ws.screw[u].setZero();
    ws.screw[u].col(0) = kin.screw.col(l);
  }
  for (int i = 0; i < m; ++i) {
    const int t = lane(i);
    if (t == 0) continue;
    const int l = kin.path[static_cast<std::size_t>(i)];
    const Vector6d s = kin.screw.col(l);
    const Eigen::Vector3d w = s.tail<3>();
    p.col(t) = kin.jacobian.col(l).head<3>();
    for (int b = 0; b < 3; ++b) r[b].col(t) = w.cross(kin.pose.linear().col(b));
    for (int k = i + 1; k < m; ++k) {
      const auto uk = static_cast<std::size_t>(k);
      ws.screw[uk].col(t) = detail::cross<1>(s, kin.screw.col(kin.path[uk]));
    }
  }

  LaneMotion v = LaneMotion::Zero(), a = LaneMotion::Zero();
  for (int i = 0; i < m; ++i) {
    const auto u = static_cast<std::size_t>(i);
    detail::stepMotion<kLanes>(ws.screw[u], qd[kin.path[u]], qdd[kin.path[u]], v, a);
    ws.velocity[u] = v;
    ws.acceleration[u] = a;
  }
  const LanePoint vp = detail::atPoint<kLanes>(v, p);
  const bool turning = !weight.rotation.isZero(0.0);
  detail::FrameColumns<kLanes> c;
  for (int i = 0; i < m; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const int l = kin.path[u];
    const LaneMotion& s = ws.screw[u];
    const LanePoint jp = detail::atPoint<kLanes>(s, p);
    detail::frameColumns<kLanes>(s, ws.velocity[u], ws.acceleration[u], v, a, p, vp, jp, c);
    LaneMotion jl;
    jl << jp, detail::angular<kLanes>(s);
    LaneScalar rq = weight.position.transpose() * jp +
                    weight.velocity.transpose() * c.dvelocity_dq +
                    weight.acceleration.transpose() * c.dacceleration_dq;
    if (turning) {
      const LanePoint w = detail::angular<kLanes>(s);
      for (int b = 0; b < 3; ++b) {
        rq += weight.rotation.col(b).transpose() * detail::cross<kLanes>(w, r[b]);
      }
    }
    const LaneScalar rqd =
        weight.velocity.transpose() * jl + weight.acceleration.transpose() * c.dacceleration_dqd;
    const LaneScalar rqdd = weight.acceleration.transpose() * jl;
    for (int t = 1; t <= count; ++t) {
      const int column = kin.path[static_cast<std::size_t>(first + t - 1)];
      H(l, column) = rq[t];
      H(n + l, column) = rqd[t];
      H(2 * n + l, column) = rqdd[t];
    }
  }
}

// The (qd, qd) block. The acceleration's quadratic part in qd is
// sum_{j above l} (s_j x s_l) qd_j qd_l in the spatial acceleration, plus w x v_p in the point's
// (w = sum w_j qd_j, v_p = sum J_j qd_j), so for j at or above l:
//   d2 a_p / dqd_j dqd_l = atPoint(s_j x s_l, p) + w_j x J_l + w_l x J_j,
//   d2 alpha / dqd_j dqd_l = w_j x w_l.
void addVelocityCurvature(const FrameKinematics& kin, const FrameWeight& weight,
                          Eigen::MatrixXd& H) {
  const int n = static_cast<int>(kin.jacobian.cols());
  const Eigen::Vector3d p = kin.pose.translation();
  const Eigen::Vector3d wl = weight.acceleration.head<3>(), wa = weight.acceleration.tail<3>();
  for (std::size_t i = 0; i < kin.path.size(); ++i) {
    const int j = kin.path[i];
    const Vector6d sj = kin.screw.col(j);
    const Eigen::Vector3d jj = kin.jacobian.col(j).head<3>(), oj = sj.tail<3>();
    for (std::size_t k = i; k < kin.path.size(); ++k) {
      const int l = kin.path[k];
      const Vector6d c = detail::cross<1>(sj, kin.screw.col(l));
      const Eigen::Vector3d jl = kin.jacobian.col(l).head<3>(), ol = kin.screw.col(l).tail<3>();
      const double value =
          wl.dot(detail::atPoint<1>(c, p) + oj.cross(jl) + ol.cross(jj)) + wa.dot(c.tail<3>());
      H(n + j, n + l) = value;
      H(n + l, n + j) = value;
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
  for (int first = 0; first < m; first += kDirections) {
    pass(kin, qd, qdd, weight, first, *out.workspace, H);
  }
  // Both triangles of the (q, q) block came out, equal to rounding: average them; the q columns
  // give the q rows.
  for (int j = 0; j < n; ++j) {
    for (int i = j + 1; i < n; ++i) {
      const double mean = 0.5 * (H(i, j) + H(j, i));
      H(i, j) = mean;
      H(j, i) = mean;
    }
    for (int i = n; i < 3 * n; ++i) H(j, i) = H(i, j);
  }
  addVelocityCurvature(kin, weight, H);
}

}  // namespace pemo::multibody
