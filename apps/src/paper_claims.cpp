#include "paper_claims.hpp"

#include <algorithm>
#include <cstdio>

namespace pemo::app {
namespace {

const PaperRun* findRun(const std::vector<PaperRun>& runs, const std::string& task,
                        const std::string& backend) {
  for (const auto& run : runs)
    if (run.task == task && run.backend == backend) return &run;
  return nullptr;
}

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, a, b, c, d);
  return buffer;
}

// A claim can only be judged on runs that exist and succeeded.
bool usable(const PaperRun* run, const std::string& task, ClaimVerdict& verdict) {
  if (!run) {
    verdict.evidence = task + " was not run";
    return false;
  }
  if (!run->success) {
    verdict.evidence = task + " did not succeed (" + run->status + ")";
    return false;
  }
  return true;
}

ClaimVerdict timeOptimal(const std::vector<PaperRun>& runs, const std::string& backend) {
  ClaimVerdict v{backend, "time-optimal: at least one motor limit is active", false, "",
                 kTimeOptimal};
  const auto* run = findRun(runs, kTimeOptimal, backend);
  if (!usable(run, kTimeOptimal, v)) return v;
  const auto& m = run->metrics;
  v.pass = m.peakMotor() >= kActiveFraction;
  v.evidence =
      format("largest normalized motor peak %.4f (>= %.2f needed); active: ", m.peakMotor(),
             kActiveFraction) +
      m.activeLimits();
  return v;
}

ClaimVerdict jointLoad(const std::vector<PaperRun>& runs, const std::string& backend) {
  ClaimVerdict v{backend,
                 "joint-load: motor limits almost inactive and lower coupling loads than "
                 "time-optimal",
                 false, "", kJointLoad};
  const auto* run = findRun(runs, kJointLoad, backend);
  const auto* reference = findRun(runs, kTimeOptimal, backend);
  if (!usable(run, kJointLoad, v) || !usable(reference, kTimeOptimal, v)) return v;
  const auto& m = run->metrics;
  const auto& r = reference->metrics;
  const bool inactive = m.peakMotor() <= kInactiveFraction;
  const bool lower = m.peakForce < r.peakForce && m.peakMoment < r.peakMoment;
  v.pass = inactive && lower;
  v.evidence = format("largest normalized motor peak %.3f (<= %.2f needed); peak |f| %.1f N vs ",
                      m.peakMotor(), kInactiveFraction, m.peakForce) +
               format("%.1f N, peak |m| %.1f N m vs %.1f N m (time-optimal)", r.peakForce,
                      m.peakMoment, r.peakMoment);
  return v;
}

ClaimVerdict verticalTorque(const std::vector<PaperRun>& runs, const std::string& backend) {
  ClaimVerdict v{backend,
                 "vertical-torque: almost all torque limits active and the first joint starts "
                 "by moving negative",
                 false, "", kVerticalTorque};
  const auto* run = findRun(runs, kVerticalTorque, backend);
  if (!usable(run, kVerticalTorque, v)) return v;
  const auto& m = run->metrics;
  const int needed = m.joints.size() <= 1 ? 1 : static_cast<int>(m.joints.size()) - 1;
  const int active = m.activeTorqueCount();
  v.pass = active >= needed && m.initialDirection < 0;
  v.evidence = format("%.0f of %.0f torque limits reach %.2f (>= %.0f needed); ", active,
                      static_cast<double>(m.joints.size()), kActiveFraction, needed) +
               "q of " + (m.joints.empty() ? std::string("?") : m.joints.front()) +
               format(" over the first %.0f %% of t_f: ", 100.0 * m.earlyFraction) +
               (m.initialDirection < 0   ? "decreasing"
                : m.initialDirection > 0 ? "increasing"
                                         : "mixed");
  return v;
}

}  // namespace

std::vector<PaperRun> bestRuns(const std::vector<PaperRun>& runs) {
  std::vector<PaperRun> best;
  for (const auto& run : runs) {
    auto it = std::find_if(best.begin(), best.end(),
                           [&](const PaperRun& b) { return b.task == run.task; });
    const bool better =
        it == best.end() || (run.success && (!it->success || run.objective < it->objective));
    if (!better) continue;
    PaperRun chosen = run;
    chosen.chosenFrom = run.backend;
    chosen.backend = kBest;
    if (it == best.end())
      best.push_back(chosen);
    else
      *it = chosen;
  }
  return best;
}

std::vector<ClaimVerdict> judgeClaims(const std::vector<PaperRun>& runs,
                                      const std::vector<std::string>& backends) {
  std::vector<ClaimVerdict> verdicts;
  for (const auto& backend : backends) {
    verdicts.push_back(timeOptimal(runs, backend));
    verdicts.push_back(jointLoad(runs, backend));
    verdicts.push_back(verticalTorque(runs, backend));
  }
  return verdicts;
}

}  // namespace pemo::app
