#pragma once
// The maxima of a violation between dense-grid points: every kind of limit (joint limits,
// acceleration, jerk, workspace bounds) picks its grid maxima and has them maximized here the
// same way, so that "verified" means the same for each.

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "pemo/tasks/verification.hpp"

namespace pemo::tasks::detail {

/// One grid maximum of one limit's violation, and the bracket [a, b] it is searched in.
struct Peak {
  LimitKind kind;
  int index;      ///< model joint, or workspace bound
  double a, b;    ///< [s] the neighbouring grid times
  double c, d;    ///< [s] golden-section probes, a < c < d < b
  double fc, fd;  ///< the violation at c and d
  bool probedC;   ///< whether this step's probe is c (else d)
  double best;    ///< the largest violation seen
  double bestT;   ///< [s] where
};

/// The violation of @p peak's limit at column @p m of @p samples.
using PeakValue =
    std::function<double(const SolutionSamples& samples, Eigen::Index m, const Peak& peak)>;

/// Appends the local maxima of @p f (one limit's violation at the grid times @p t) that are to be
/// searched (with @p searching: whose three-point parabola rises above -@p margin) or, without a
/// search, that violate the limit by more than @p tolerance at an interior grid point.
void gridPeaks(const Eigen::VectorXd& t, const Eigen::VectorXd& f, LimitKind kind, int index,
               double tolerance, double margin, bool searching, std::vector<Peak>& peaks);

/// Golden-section maximization of every peak in its bracket, all in lockstep so that each step is
/// one evaluation of the motion (@p at) at all peaks' probe times.
void searchPeaks(std::vector<Peak>& peaks, const PeakValue& value, const MotionAt& at);

/// Raises @p worst (the Violation of a peak's kind, from @p worstOf) to each peak's best value,
/// and lists the interior peaks above @p tolerance in @p violations for refinement.
void reportPeaks(const std::vector<Peak>& peaks, double tf, double tolerance,
                 const std::function<Violation&(LimitKind)>& worstOf,
                 std::vector<GridViolation>& violations);

}  // namespace pemo::tasks::detail
