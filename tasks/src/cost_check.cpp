#include "pemo/tasks/cost_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "cost_links.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/dynamics.hpp"

namespace pemo::tasks {
namespace {

// About the cube root of the machine epsilon: the step that balances the truncation error of
// central differences against their rounding.
constexpr double kRelativeStep = 6e-6;
// Below this share of the value (per unit of z) a derivative is the differences' rounding.
constexpr double kFloor = 1e-5;

constexpr int kGroupCount = 7;
const char* const kGroups[kGroupCount] = {"t", "q", "qd", "qdd", "tau", "wrench", "link"};

// Worst errors per group of one kind of derivative (e.g. the running cost's gradient).
class Tally {
 public:
  /// @p wrenches and @p links: numbers of z entries of each.
  Tally(std::string prefix, std::string suffix, int nq, int wrenches, int links)
      : prefix_(std::move(prefix)),
        suffix_(std::move(suffix)),
        nq_(nq),
        wrenches_(wrenches),
        links_(links) {}

  void record(int m, double analytic, double difference, double floor, double t) {
    const double scale = std::max({std::abs(analytic), std::abs(difference), floor});
    const double error = scale > 0.0 ? std::abs(analytic - difference) / scale : 0.0;
    const auto [group, entry] = groupOf(m);
    used_ = true;
    if (!(error <= worst_[group].worst)) worst_[group] = {"", error, t, entry};
  }

  void appendTo(std::vector<QuantityCheck>& out) const {
    if (!used_) return;
    for (int g = 0; g < kGroupCount; ++g) {
      if ((g == 5 && wrenches_ == 0) || (g == 6 && links_ == 0)) continue;
      QuantityCheck q = worst_[g];
      q.quantity = prefix_ + kGroups[g] + suffix_;
      out.push_back(q);
    }
  }

 private:
  // Group of z entry m (index into kGroups) and the entry's index within it.
  std::pair<int, int> groupOf(int m) const {
    if (m == 0) return {0, 0};
    if (m - 1 < 4 * nq_) return {1 + (m - 1) / nq_, (m - 1) % nq_};
    m -= 1 + 4 * nq_;
    return m < wrenches_ ? std::pair{5, m} : std::pair{6, m - wrenches_};
  }

  std::string prefix_, suffix_;
  int nq_;
  int wrenches_, links_;
  bool used_ = false;
  QuantityCheck worst_[kGroupCount];
};

struct Evaluation {
  CostInstance& cost;
  bool running;
  double operator()(const CostSample& s, CostGradient& g) const {
    return running ? cost.running(s, g) : cost.terminal(s, g);
  }
};

void checkAt(CostInstance& cost, bool running, CostSample& sample, Tally& gradient,
             Tally& hessian) {
  const Evaluation eval{cost, running};
  const int nz = sampleDimension(sample);
  CostGradient g0 = cost.makeGradient(), gp = cost.makeGradient(), gm = cost.makeGradient();
  const double value = eval(sample, g0);
  Eigen::MatrixXd h(nz, nz);
  const bool hasHessian = cost.secondDerivatives(running, sample, h);
  double gradientNorm = 0.0;
  for (int m = 0; m < nz; ++m)
    gradientNorm = std::max(gradientNorm, std::abs(gradientEntry(g0, m)));
  for (int m = 0; m < nz; ++m) {
    double& z = sampleEntry(sample, m);
    const double z0 = z;
    const double width = std::max(1.0, std::abs(z0));
    // A step that is exact in floating point, so that the quotient divides by the true one.
    const double step = (z0 + kRelativeStep * width) - z0;
    z = z0 + step;
    const double plus = eval(sample, gp);
    z = z0 - step;
    const double minus = eval(sample, gm);
    z = z0;
    gradient.record(m, gradientEntry(g0, m), (plus - minus) / (2.0 * step),
                    kFloor * (1.0 + std::abs(value)) / width, sample.t);
    if (!hasHessian) continue;
    for (int r = 0; r < nz; ++r)
      hessian.record(r, h(r, m), (gradientEntry(gp, r) - gradientEntry(gm, r)) / (2.0 * step),
                     kFloor * (1.0 + gradientNorm) / width, sample.t);
  }
}

}  // namespace

const QuantityCheck* CostCheck::failure() const {
  const QuantityCheck* worst = nullptr;
  for (const auto& q : quantities)
    if (!(q.worst <= tolerance) && (!worst || !(q.worst <= worst->worst))) worst = &q;
  return worst;
}

CostCheck checkCostDerivatives(const multibody::Model& model, const TaskSpec& spec,
                               CostInstance& cost, const CostCheckOptions& options) {
  const int nq = cost.nq();
  CostSample sample = cost.makeSample();
  const auto wrenches = static_cast<int>(sample.wrench.size());
  const auto links = static_cast<int>(sample.link.size());
  Tally dL("dL/d", "", nq, wrenches, links), dPhi("dPhi/d", "", nq, wrenches, links);
  Tally d2L("d2L/d", " dz", nq, wrenches, links), d2Phi("d2Phi/d", " dz", nq, wrenches, links);
  const double tf = spec.trajectory.finalTime.value;
  std::mt19937 random(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto within = [&](double lower, double upper) {
    return lower + (upper - lower) * unit(random);
  };
  multibody::Data data(model);
  detail::CostLinks kinematics(model, cost);
  Eigen::VectorXd q(nq), qd(nq), qdd(nq);
  for (int k = 0; k < options.samples; ++k) {
    for (int i = 0; i < nq; ++i) {
      const double lower =
          std::isfinite(spec.limits.lower[i]) ? spec.limits.lower[i] : spec.start[i] - M_PI;
      const double upper =
          std::isfinite(spec.limits.upper[i]) ? spec.limits.upper[i] : spec.start[i] + M_PI;
      const double v = spec.limits.velocity[i];
      q[i] = within(lower, upper);
      qd[i] = within(-v, v);
      qdd[i] = within(-4.0 * v / tf, 4.0 * v / tf);
    }
    multibody::computeInverseDynamics(model, data, q, qd, qdd);
    sample.t = within(0.0, tf);
    sample.q = q;
    sample.qd = qd;
    sample.qdd = qdd;
    sample.tau = data.tau;
    const auto& indices = cost.wrenchJointIndices();
    for (std::size_t w = 0; w < indices.size(); ++w)
      sample.wrench.col(static_cast<Eigen::Index>(w)) = data.wrench[indices[w]];
    kinematics.evaluate(q, qd, qdd, sample.link);
    checkAt(cost, true, sample, dL, d2L);
    if (!cost.hasTerminal()) continue;
    sample.t = tf;
    checkAt(cost, false, sample, dPhi, d2Phi);
  }
  CostCheck check;
  check.samples = options.samples;
  check.tolerance = options.tolerance;
  for (const Tally* tally : {&dL, &d2L, &dPhi, &d2Phi}) tally->appendTo(check.quantities);
  return check;
}

std::string formatCostCheck(const CostCheck& check) {
  std::ostringstream out;
  char line[160];
  std::snprintf(line, sizeof line, "%-16s %14s %10s %6s  %s\n", "QUANTITY", "WORST REL ERR",
                "AT T [s]", "ENTRY", "RESULT");
  out << line;
  for (const auto& q : check.quantities) {
    std::snprintf(line, sizeof line, "%-16s %14.3e %10.4f %6d  %s\n", q.quantity.c_str(), q.worst,
                  q.t, q.entry, q.worst <= check.tolerance ? "ok" : "MISMATCH");
    out << line;
  }
  return out.str();
}

}  // namespace pemo::tasks
