#include "pemo/tasks/cost_plugin.hpp"

namespace pemo::tasks {
namespace {

// One template for the sample and its gradient, which share the layout.
template <class S>
auto& entryOf(S& s, int m) {
  const auto nq = static_cast<int>(s.q.size());
  if (m == 0) return s.t;
  --m;
  if (m < nq) return s.q[m];
  if (m < 2 * nq) return s.qd[m - nq];
  if (m < 3 * nq) return s.qdd[m - 2 * nq];
  if (m < 4 * nq) return s.tau[m - 3 * nq];
  m -= 4 * nq;
  if (m < s.wrench.size()) return s.wrench.data()[m];
  return s.link.data()[m - s.wrench.size()];
}

}  // namespace

double& sampleEntry(CostSample& sample, int m) {
  return entryOf(sample, m);
}

double gradientEntry(const CostGradient& gradient, int m) {
  return entryOf(gradient, m);
}

int sampleDimension(const CostSample& sample) {
  return static_cast<int>(1 + 4 * sample.q.size() + sample.wrench.size() + sample.link.size());
}

}  // namespace pemo::tasks
