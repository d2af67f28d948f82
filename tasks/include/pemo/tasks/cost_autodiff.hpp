/// @file
/// Automatic differentiation for cost plugins: write L (and Phi) once, as a template over the
/// scalar type, and get exact first and second derivatives (forward mode, Eigen's
/// AutoDiffScalar from unsupported/Eigen/AutoDiff).
///
/// @code
/// class Effort : public pemo::sdk::AutoDiffCost<Effort> {
///  public:
///   Effort(const pemo::sdk::Params&, const pemo::sdk::ModelInfo&) {}
///   template <class S>
///   S runningValue(const pemo::sdk::SampleOf<S>& s) const { return s.tau.squaredNorm(); }
/// };
/// PEMO_COST_PLUGIN(Effort, "effort", "1.0.0")
/// @endcode
///
/// Every sample quantity is an independent variable, so a gradient costs about n_z = 1 + 4 nq
/// + 6 (wrench joints) + 24 (links) times the value and a Hessian n_z² (docs/benchmarks.md has
/// the ratio against hand-written derivatives). Link kinematics (Cost::links()) are read with
/// the same names as in a Sample, e.g. `s.linkAcceleration(0)`.
#ifndef PEMO_TASKS_COST_AUTODIFF_HPP
#define PEMO_TASKS_COST_AUTODIFF_HPP

// Eigen/Core first: the unsupported module does not include what it uses.
#include <Eigen/Core>
// clang-format off
#include <unsupported/Eigen/AutoDiff>
// clang-format on
#include <utility>

#include "pemo/tasks/cost_sdk.hpp"

namespace pemo::sdk {

/// A Sample in scalar type S: t [s], q, qd, qdd, tau (nq each), wrench columns (6 each), the
/// joint limits in force (plain numbers: they are constants of the problem) and the link
/// columns (LinkParts names their parts).
template <class S>
struct SampleOf : LinkParts<SampleOf<S>> {
  using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;
  S t;
  Vector q, qd, qdd, tau;
  Eigen::Matrix<S, 6, Eigen::Dynamic> wrenches;
  const Limits* limits = nullptr;
  Eigen::Matrix<S, PEMO_COST_LINK_SIZE, Eigen::Dynamic> links;
};

namespace detail {

// Loads the sample into x, every entry of z = (t, q, qd, qdd, tau, wrenches, links) made an
// independent variable by seed(value, index).
template <class S, class Seed>
void loadSample(const Sample& s, SampleOf<S>& x, Seed&& seed) {
  const auto nq = s.q.size();
  const auto nw = s.wrenches.cols();
  x.q.resize(nq);
  x.qd.resize(nq);
  x.qdd.resize(nq);
  x.tau.resize(nq);
  x.wrenches.resize(6, nw);
  x.links.resize(PEMO_COST_LINK_SIZE, s.links.cols());
  int m = 0;
  x.t = seed(s.t, m++);
  for (auto [out, in] : {std::pair{&x.q, &s.q}, std::pair{&x.qd, &s.qd}, std::pair{&x.qdd, &s.qdd},
                         std::pair{&x.tau, &s.tau}})
    for (Eigen::Index i = 0; i < nq; ++i) (*out)[i] = seed((*in)[i], m++);
  for (Eigen::Index k = 0; k < nw; ++k)
    for (int c = 0; c < 6; ++c) x.wrenches(c, k) = seed(s.wrenches(c, k), m++);
  for (Eigen::Index k = 0; k < s.links.cols(); ++k)
    for (int c = 0; c < PEMO_COST_LINK_SIZE; ++c) x.links(c, k) = seed(s.links(c, k), m++);
  x.limits = &s.limits;
}

template <class D>
void storeGradient(const Eigen::MatrixBase<D>& d, Gradient& g) {
  // Constants have no derivative vector: a cost that ignores the sample is flat.
  if (d.size() == 0) return;
  const auto nq = g.q.size();
  int m = 0;
  g.t = d[m++];
  for (auto* out : {&g.q, &g.qd, &g.qdd, &g.tau})
    for (Eigen::Index i = 0; i < nq; ++i) (*out)[i] = d[m++];
  for (Eigen::Index k = 0; k < g.wrenches.cols(); ++k)
    for (int c = 0; c < 6; ++c) g.wrenches(c, k) = d[m++];
  for (Eigen::Index k = 0; k < g.links.cols(); ++k)
    for (int c = 0; c < PEMO_COST_LINK_SIZE; ++c) g.links(c, k) = d[m++];
}

}  // namespace detail

/// Base of a cost whose derivatives are automatic. Derived (CRTP) defines
/// `template <class S> S runningValue(const SampleOf<S>&) const` and, for a terminal term,
/// `terminalValue` of the same form together with `bool hasTerminal() const override`.
template <class Derived>
class AutoDiffCost : public Cost {
 public:
  /// Up to this many sample quantities (nq <= 15 without wrenches, 7 with 5 wrenches, 9 with
  /// one link) the
  /// gradient's derivative vectors live on the stack: no allocation per operation.
  static constexpr int kInline = 64;
  using Inline = Eigen::AutoDiffScalar<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kInline, 1>>;
  using First = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  using Second = Eigen::AutoDiffScalar<Eigen::Matrix<First, Eigen::Dynamic, 1>>;

  double running(const Sample& s, Gradient& g) const override {
    return size(s) <= kInline ? first<true, Inline>(s, g) : first<true, First>(s, g);
  }
  double terminal(const Sample& s, Gradient& g) const override {
    return size(s) <= kInline ? first<false, Inline>(s, g) : first<false, First>(s, g);
  }
  // Not final: a derived class may hand-write a Hessian and keep the automatic gradient.
  bool runningHessian(const Sample& s, Hessian& h) const override { return second<true>(s, h); }
  bool terminalHessian(const Sample& s, Hessian& h) const override { return second<false>(s, h); }

  /// The default terminal term: none.
  template <class S>
  S terminalValue(const SampleOf<S>&) const {
    return S(0.0);
  }

 private:
  template <bool Running, class S>
  S value(const SampleOf<S>& x) const {
    const auto& self = static_cast<const Derived&>(*this);
    if constexpr (Running)
      return self.template runningValue<S>(x);
    else
      return self.template terminalValue<S>(x);
  }

  static int size(const Sample& s) {
    return static_cast<int>(1 + 4 * s.q.size() + s.wrenches.size() + s.links.size());
  }

  template <bool Running, class AD>
  double first(const Sample& s, Gradient& g) const {
    const int nz = size(s);
    SampleOf<AD> x;
    detail::loadSample(s, x, [nz](double v, int m) { return AD(v, nz, m); });
    const AD y = value<Running>(x);
    detail::storeGradient(y.derivatives(), g);
    return y.value();
  }

  // Nested forward mode: the outer derivatives of the inner ones are the Hessian. The seeds'
  // outer derivatives are constants (no inner derivatives), which Eigen widens on use.
  template <bool Running>
  bool second(const Sample& s, Hessian& h) const {
    const int nz = static_cast<int>(h.matrix.rows());
    SampleOf<Second> x;
    detail::loadSample(s, x, [nz](double v, int m) { return Second(First(v, nz, m), nz, m); });
    const Second y = value<Running>(x);
    if (y.derivatives().size() == 0) return true;
    for (int r = 0; r < nz; ++r) {
      const auto& d = y.derivatives()[r].derivatives();
      if (d.size() == nz) h.matrix.col(r) = d;
    }
    return true;
  }
};

}  // namespace pemo::sdk

#endif  // PEMO_TASKS_COST_AUTODIFF_HPP
