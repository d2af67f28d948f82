// Via points at free times. τ_v is a variable of x and the rows sit at q(τ_v) = Σ_c d_c N_c(τ_v),
// wherever τ_v is; since it moves between spans, a row's fixed Jacobian block covers every free
// control point of its joints (nonzero only on τ_v's span) and τ_v's column, ∂r/∂τ = G q'(τ) with
// G = ∂r/∂q and q' the derivative in normalized time. With g = Gᵀλ and H = Σ_r λ_r ∂²r_r/∂q², the
// Lagrangian's second derivatives are N_c N_s H between control points, (H q')_j N_c + g_j N'_c
// between τ and d_jc, and q'ᵀ H q' + gᵀ q'' on τ's diagonal. The order rows keep two free via
// points that follow each other in the file kViaTimeGap apart.

#include <algorithm>
#include <cmath>
#include <limits>

#include "nlp/constraint_sets.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/frame_kinematics.hpp"
#include "pose_error.hpp"

namespace pemo::tasks::detail {
namespace {

class FreeViaRows final : public ConstraintSet {
 public:
  explicit FreeViaRows(const ConstraintContext& c) : model_(c.model), variables_(c.variables) {
    const int J = variables_.numJoints();
    const int p = variables_.basis().degree();
    const auto& boundary = variables_.boundary();
    firstFree_ = boundary.numFixedPerEnd();
    perJoint_ = boundary.numFreePerJoint();
    const int place = variables_.numSamples();
    bool poses = false;
    for (std::size_t v = 0; v < c.spec.viaPoints.size(); ++v) {
      const ViaPoint& spec = c.spec.viaPoints[v];
      if (!spec.freeTime) continue;
      Via via{&spec,     {}, static_cast<Eigen::Index>(v), variables_.viaTimeIndex(v),
              numRows(), 0,  hessianEntries().size(),      {}};
      if (spec.isJoints()) {
        for (int j = 0; j < J; ++j)
          if (!std::isnan(spec.q[j])) {
            via.joints.push_back(j);
            addRow(place, spec.q[j] - spec.jointTolerance, spec.q[j] + spec.jointTolerance);
          }
      } else {
        poses = true;
        via.frame = targetFrame(c.model, spec.pose);
        for (int j = 0; j < J; ++j) via.joints.push_back(j);
        for (int row = 0; row < poseResidualSize(spec.pose); ++row) {
          const RowBounds bounds = poseResidualBounds(spec.pose, row);
          addRow(place, bounds.lower, bounds.upper);
        }
      }
      via.rows = numRows() - via.firstRow;
      for (int row = 0; row < via.rows; ++row) {
        const RowJoints joints = rowJoints(via, row);
        for (int a = joints.first * perJoint_; a < joints.end * perJoint_; ++a)
          addEntry(via.firstRow + row, column(via, a));
        addEntry(via.firstRow + row, via.column);
      }
      // Lower triangle: the control point pairs (a pose only; joint values are linear in them),
      // then τ's row. Columns grow with the local index and τ's lies beyond every control point.
      const int L = numLocal(via);
      if (!spec.isJoints())
        for (int a = 0; a < L; ++a)
          for (int e = 0; e <= a; ++e) addHessianEntry(column(via, a), column(via, e));
      for (int e = 0; e < L; ++e) addHessianEntry(via.column, column(via, e));
      addHessianEntry(via.column, via.column);
      vias_.push_back(std::move(via));
    }
    if (vias_.empty()) return;
    if (poses) {
      data_ = std::make_unique<multibody::Data>(c.model);
      kin_ = std::make_unique<multibody::FrameKinematics>(c.model);
    }
    const int rows = std::max(7, J);  // a pose's, or one per joint of joint values
    r_.resize(7);
    w_.resize(rows);
    w3_.resize(3);
    w7_.resize(7);
    G_.resize(rows, J);
    H_.resize(J, J);
    scratch_.resize(J, J);
    q_.resize(J);
    dq_.resize(J);
    ddq_.resize(J);
    g_.resize(J);
    Hdq_.resize(J);
    active_.reserve(static_cast<std::size_t>(J * (p + 1)));
  }

  void values(const SampleState& state, const Scatter& c) const override {
    for (const Via& via : vias_) {
      evaluate(state, via);
      if (via.spec->isJoints()) {
        for (int row = 0; row < via.rows; ++row)
          c[static_cast<std::size_t>(via.firstRow + row)] = q_[via.joints[row]];
        continue;
      }
      poseResidual(via.spec->pose, kin_->pose, r_.head(via.rows));
      for (int row = 0; row < via.rows; ++row)
        c[static_cast<std::size_t>(via.firstRow + row)] = r_[row];
    }
  }

  void jacobian(const SampleState& state, const Scatter& values) const override {
    std::size_t e = 0;
    for (const Via& via : vias_) {
      evaluate(state, via);
      residualJacobian(via);
      for (int row = 0; row < via.rows; ++row) {
        const RowJoints joints = rowJoints(via, row);
        for (int a = joints.first * perJoint_; a < joints.end * perJoint_; ++a) {
          const int j = via.joints[static_cast<std::size_t>(a / perJoint_)];
          values[e++] = G_(row, j) * basisAt(0, firstFree_ + a % perJoint_);
        }
        values[e++] = G_.row(row).dot(dq_);
      }
    }
  }

  Key key(int row) const override { return {row, 0.0}; }

  void addSecondDerivatives(const SampleState& state, const Eigen::VectorXd& lambda,
                            const Scatter& values) const override {
    for (const Via& via : vias_) {
      w_.head(via.rows) = lambda.segment(via.firstRow, via.rows);
      if (w_.head(via.rows).isZero(0.0)) continue;
      evaluate(state, via);
      residualJacobian(via);
      g_.noalias() = G_.topRows(via.rows).transpose() * w_.head(via.rows);
      H_.setZero();
      const bool pose = !via.spec->isJoints();
      if (pose) {
        Eigen::VectorXd& weights = via.rows == 3 ? w3_ : w7_;  // sized: no allocation
        weights = w_.head(via.rows);
        addPoseResidualHessian(model_, via.spec->pose, *kin_, weights, H_, scratch_);
      }
      Hdq_.noalias() = H_ * dq_;
      // The free control points on τ's span: their local index, joint and N, N'.
      active_.clear();
      const int p = variables_.basis().degree();
      for (std::size_t slot = 0; slot < via.joints.size(); ++slot)
        for (int point = span_ - p; point <= span_; ++point) {
          const int c = point - firstFree_;
          if (c < 0 || c >= perJoint_) continue;
          active_.push_back({static_cast<int>(slot) * perJoint_ + c, via.joints[slot],
                             basisAt(0, point), basisAt(1, point)});
        }
      const std::size_t base = via.firstHessian;
      const int L = numLocal(via);
      if (pose)
        for (const Active& a : active_)
          for (const Active& b : active_)
            if (a.local >= b.local)
              values[base + triangle(a.local) + static_cast<std::size_t>(b.local)] +=
                  a.N * b.N * H_(a.joint, b.joint);
      const std::size_t tauRow = base + (pose ? triangle(L) : 0);
      for (const Active& a : active_)
        values[tauRow + static_cast<std::size_t>(a.local)] +=
            Hdq_[a.joint] * a.N + g_[a.joint] * a.dN;
      values[tauRow + static_cast<std::size_t>(L)] += dq_.dot(Hdq_) + g_.dot(ddq_);
    }
  }

 private:
  struct Via {
    const ViaPoint* spec;
    multibody::BodyFrame frame;  ///< of a pose
    Eigen::Index index;          ///< among the spec's via points
    int column;                  ///< of τ in x
    int firstRow, rows;
    std::size_t firstHessian;  ///< its first entry in hessianEntries()
    /// The joints of its rows, ascending; its local control points are joint slot s's free
    /// points at s * perJoint_ .. (s + 1) * perJoint_ - 1.
    std::vector<int> joints;
  };
  /// The joint slots [first, end) of a row: all of a pose's, one per row of joint values.
  struct RowJoints {
    int first, end;
  };
  struct Active {
    int local, joint;
    double N, dN;
  };

  RowJoints rowJoints(const Via& via, int row) const {
    if (via.spec->isJoints()) return {row, row + 1};
    return {0, static_cast<int>(via.joints.size())};
  }
  int numLocal(const Via& via) const { return static_cast<int>(via.joints.size()) * perJoint_; }
  int column(const Via& via, int local) const {
    return variables_.boundary().freeIndex(via.joints[static_cast<std::size_t>(local / perJoint_)],
                                           firstFree_ + local % perJoint_);
  }
  static std::size_t triangle(int a) {
    return static_cast<std::size_t>(a) * static_cast<std::size_t>(a + 1) / 2;
  }
  /// d^order N_point / dτ^order at the τ of the last evaluate(); 0 off its span.
  double basisAt(int order, int point) const {
    const int r = point - span_ + variables_.basis().degree();
    return r >= 0 && r <= variables_.basis().degree() ? ders_(order, r) : 0.0;
  }

  /// q, q', q'' at the via's τ, and a pose's frame kinematics there. A τ beyond [0, 1] (an
  /// iterate outside its bounds, which a preconditioned SLSQP holds as rows it may screen out)
  /// continues the end span's polynomial: defined, smooth and with exact derivatives, so the
  /// solver sees the rows grow and steps back instead of the evaluation failing.
  void evaluate(const SampleState& state, const Via& via) const {
    const int p = variables_.basis().degree();
    const double tau = state.viaTimes[via.index];
    span_ = variables_.basis().findSpan(std::clamp(tau, 0.0, 1.0));
    variables_.basis().basisDerivatives(span_, tau, 2, ders_);
    q_.setZero();
    dq_.setZero();
    ddq_.setZero();
    for (int r = 0; r <= p; ++r) {
      const auto d = state.D.col(span_ - p + r);
      q_ += d * ders_(0, r);
      dq_ += d * ders_(1, r);
      ddq_ += d * ders_(2, r);
    }
    if (!via.spec->isJoints())
      multibody::computeFrameJacobian(model_, *data_, via.frame, q_, *kin_);
  }

  /// G = ∂r/∂q of the via's rows into G_'s top rows (after evaluate()).
  void residualJacobian(const Via& via) const {
    if (!via.spec->isJoints()) {
      poseResidualJacobian(via.spec->pose, *kin_, G_.topRows(via.rows));
      return;
    }
    G_.topRows(via.rows).setZero();
    for (int row = 0; row < via.rows; ++row)
      G_(row, via.joints[static_cast<std::size_t>(row)]) = 1.0;
  }

  const multibody::Model& model_;
  const SplineVariables& variables_;
  int firstFree_ = 0, perJoint_ = 0;
  std::vector<Via> vias_;
  // Evaluation buffers: the sets are const to the problem, their evaluation state is not.
  std::unique_ptr<multibody::Data> data_;
  std::unique_ptr<multibody::FrameKinematics> kin_;
  mutable int span_ = 0;
  mutable spline::BasisDerivatives ders_;
  mutable Eigen::VectorXd r_, w_, w3_, w7_, q_, dq_, ddq_, g_, Hdq_;
  mutable Eigen::MatrixXd G_, H_, scratch_;
  mutable std::vector<Active> active_;
};

// τ_b - τ_a >= kViaTimeGap for free via points a, b next to each other in the file; a free via
// point next to a given time is kept from it by its bounds (SplineVariables).
class ViaOrderRows final : public ConstraintSet {
 public:
  explicit ViaOrderRows(const ConstraintContext& c) {
    const auto& vias = c.spec.viaPoints;
    for (std::size_t v = 1; v < vias.size(); ++v) {
      if (!(vias[v - 1].freeTime && vias[v].freeTime)) continue;
      const int row = numRows();
      pairs_.push_back({static_cast<Eigen::Index>(v - 1), static_cast<Eigen::Index>(v)});
      addRow(c.variables.numSamples(), kViaTimeGap, std::numeric_limits<double>::infinity());
      addEntry(row, c.variables.viaTimeIndex(v - 1));
      addEntry(row, c.variables.viaTimeIndex(v));
    }
  }

  void values(const SampleState& state, const Scatter& c) const override {
    for (std::size_t row = 0; row < pairs_.size(); ++row)
      c[row] = state.viaTimes[pairs_[row].after] - state.viaTimes[pairs_[row].before];
  }

  void jacobian(const SampleState& state, const Scatter& values) const override {
    (void)state;
    for (std::size_t row = 0; row < pairs_.size(); ++row) {
      values[2 * row] = -1.0;
      values[2 * row + 1] = 1.0;
    }
  }

  Key key(int row) const override { return {row, 0.0}; }

 private:
  struct Pair {
    Eigen::Index before, after;
  };
  std::vector<Pair> pairs_;
};

}  // namespace

std::unique_ptr<ConstraintSet> makeFreeViaRows(const ConstraintContext& context) {
  return std::make_unique<FreeViaRows>(context);
}

std::unique_ptr<ConstraintSet> makeViaOrderRows(const ConstraintContext& context) {
  return std::make_unique<ViaOrderRows>(context);
}

}  // namespace pemo::tasks::detail
