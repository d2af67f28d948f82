#include "nlp/cost_curvature.hpp"

#include <algorithm>
#include <cmath>

namespace pemo::tasks::detail {

namespace {
// Central differences of an exact gradient: the error is O(h²) times ℓ's third derivative
// (zero for costs at most quadratic in z) plus rounding of eps |∇ℓ| / h.
constexpr double kRelativeStep = 1e-5;
}  // namespace

CostCurvature::CostCurvature(CostInstance& cost)
    : cost_(cost),
      nq_(cost.nq()),
      shifted_(cost.makeSample()),
      gradient_(cost.makeGradient()),
      plus_(sampleDimension(shifted_)),
      minus_(sampleDimension(shifted_)) {
  size_ = sampleDimension(shifted_);
  wrenchSize_ = static_cast<int>(shifted_.wrench.size());
}

void CostCurvature::read(const CostGradient& gradient, Eigen::Ref<Eigen::VectorXd> out) const {
  for (int m = 0; m < size_; ++m) out[m] = gradientEntry(gradient, m);
}

void CostCurvature::call(bool running, const CostSample& sample) {
  if (running)
    cost_.running(sample, gradient_);
  else
    cost_.terminal(sample, gradient_);
}

void CostCurvature::evaluate(bool running, const CostSample& sample, Eigen::VectorXd& gradient,
                             Eigen::MatrixXd& hessian) {
  call(running, sample);
  read(gradient_, gradient);
  if (cost_.secondDerivatives(running, sample, hessian)) return;
  shifted_.t = sample.t;
  shifted_.q = sample.q;
  shifted_.qd = sample.qd;
  shifted_.qdd = sample.qdd;
  shifted_.tau = sample.tau;
  shifted_.wrench = sample.wrench;
  shifted_.link = sample.link;
  for (int m = 0; m < size_; ++m) {
    double& z = sampleEntry(shifted_, m);
    const double z0 = z;
    const double h = kRelativeStep * std::max(1.0, std::abs(z0));
    z = z0 + h;
    call(running, shifted_);
    read(gradient_, plus_);
    z = z0 - h;
    call(running, shifted_);
    read(gradient_, minus_);
    z = z0;
    hessian.col(m) = (plus_ - minus_) / (2.0 * h);
  }
  // The differences are symmetric only to rounding; the Lagrangian Hessian is symmetric.
  for (int a = 0; a < size_; ++a)
    for (int b = 0; b < a; ++b)
      hessian(a, b) = hessian(b, a) = 0.5 * (hessian(a, b) + hessian(b, a));
}

}  // namespace pemo::tasks::detail
