#pragma once

// The variables of the point-to-point NLP: the free B-spline control points (through the
// boundary map) and t_f when it is free, with the sampled basis every piece evaluates them on.

#include <vector>

#include <Eigen/Core>

#include "pemo/spline/boundary_map.hpp"
#include "pemo/spline/bspline_basis.hpp"
#include "pemo/spline/joint_trajectory.hpp"
#include "pemo/spline/sampled_basis.hpp"
#include "pemo/tasks/refinement_row.hpp"
#include "pemo/tasks/task_spec.hpp"

namespace pemo::tasks::detail {

/// Two normalized times closer than this are the same sample.
constexpr double kSameTime = 1e-12;

/// x = (free control points, joint-major; t_f when free; the normalized time of every via point
/// without a given time, in the spec's order). The samples are the uniform grid of
/// spec.trajectory.samples and the refinement times, sorted and merged; the pieces of the
/// problem put their rows at these samples.
class SplineVariables {
 public:
  /// Throws InputError for a refinement time outside (0, 1).
  SplineVariables(const TaskSpec& spec, const std::vector<RefinementRow>& refinement);

  const TaskSpec& spec() const { return spec_; }
  int size() const { return size_; }
  int numJoints() const { return boundary_.numJoints(); }
  /// Index of t_f in x, or -1 when t_f is fixed.
  int finalTimeIndex() const { return finalTimeIndex_; }
  /// t_f [s] at x.
  double finalTime(const Eigen::VectorXd& x) const;
  /// Index in x of via point v's normalized time, or -1 when its time is given.
  int viaTimeIndex(std::size_t v) const { return viaTimeIndex_[v]; }
  /// The normalized time of every via point at x (spec order) into `times` (sized already).
  void viaTimes(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> times) const;
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

  const spline::BSplineBasis& basis() const { return basis_; }
  const spline::BoundaryMap& boundary() const { return boundary_; }
  const spline::SampledBasis& samples() const { return samples_; }
  int numSamples() const { return samples_.numSamples(); }
  /// True when sample k lies on the uniform grid (it then carries quadrature weight and every
  /// sampled limit), false for a refinement sample.
  bool uniformSample(int k) const;
  /// d^order/dτ^order of the basis function first(k) + r at sample k (r = 0..degree).
  double basisAt(int order, int k, int r) const {
    const auto& N = samples_.N[static_cast<std::size_t>(order)];
    return N.valuePtr()[N.outerIndexPtr()[k] + r];
  }
  /// Column of control point first(k) + r of joint j at sample k in x, or -1 when it is fixed.
  int column(int joint, int k, int r) const {
    return boundary_.freeIndex(joint, samples_.first[k] + r);
  }

  /// Two free control points of sample k's span that a row curved in q(t_k) couples: columns
  /// a >= e of x, control point r of joint j and s of joint i.
  struct SpanPair {
    int a, e, j, r, i, s;
  };
  /// Every such pair of sample k, in the order a row's lower-triangle Hessian entries take.
  std::vector<SpanPair> spanPairs(int k) const;

  /// All control points (J x n) from x into D; throws InputError when x has the wrong size.
  void expand(const Eigen::VectorXd& x, Eigen::MatrixXd& D) const;
  /// The paper's initial guess (interpolated start, supports, goal; perturbed if the spec says
  /// so).
  Eigen::VectorXd initial() const;
  spline::JointTrajectory trajectory(const Eigen::VectorXd& x) const;
  /// x of a trajectory on the same basis (the boundary entries are ignored; free via times at
  /// their initial guess).
  Eigen::VectorXd of(const spline::JointTrajectory& trajectory) const;

 private:
  void setInitialViaTimes(Eigen::VectorXd& x) const;

  const TaskSpec& spec_;
  spline::BSplineBasis basis_;
  spline::BoundaryMap boundary_;
  spline::SampledBasis samples_;
  int size_ = 0;
  int finalTimeIndex_ = -1;
  std::vector<int> viaTimeIndex_;
  Eigen::VectorXd lower_, upper_;
};

}  // namespace pemo::tasks::detail
