#include "row_screen.hpp"

#include <algorithm>
#include <cmath>

namespace pemo::solvers::detail {

namespace {
// Rounds after which every row is carried. On the paper's problems one round adds what is
// needed (docs/solvers.md); the cap keeps a pathological problem from looping.
constexpr int kMaxRounds = 3;
}  // namespace

RowScreen::RowScreen(Evaluator& evaluator, double margin)
    : evaluator_(evaluator),
      margin_(margin),
      m_(evaluator.numConstraints()),
      values_(evaluator.numConstraints() + evaluator.numVariables()),
      lower_(values_.size()),
      upper_(values_.size()) {
  lower_ << evaluator.constraintLower(), evaluator.variableLower();
  upper_ << evaluator.constraintUpper(), evaluator.variableUpper();
}

bool RowScreen::evaluate(const double* x) {
  const int n = evaluator_.numVariables();
  std::copy(x, x + n, values_.data() + m_);
  return m_ == 0 || evaluator_.constraints(x, values_.data());
}

bool RowScreen::screened(int row) const {
  return margin_ > 0.0 && std::isfinite(lower_[row]) && std::isfinite(upper_[row]) &&
         lower_[row] < upper_[row];
}

bool RowScreen::near(int row) const {
  const double halfWidth = 0.5 * (upper_[row] - lower_[row]);
  return !(std::fabs(values_[row] - 0.5 * (upper_[row] + lower_[row])) <=
           (1.0 - margin_) * halfWidth);
}

std::vector<char> RowScreen::start(const double* x) {
  const auto rows = static_cast<int>(values_.size());
  std::vector<char> keep(static_cast<std::size_t>(rows), 1);
  if (!evaluate(x)) return keep;
  for (int j = 0; j < rows; ++j) {
    keep[std::size_t(j)] = !screened(j) || near(j);
    leftOut_ = leftOut_ || !keep[std::size_t(j)];
  }
  return keep;
}

bool RowScreen::add(const double* x, std::vector<char>& keep, bool boundsCarried) {
  const auto rows = static_cast<int>(values_.size());
  bool added = false;
  const bool evaluated = evaluate(x);
  for (int j = 0; j < rows; ++j) {
    if (keep[std::size_t(j)] || (evaluated && !near(j))) continue;
    keep[std::size_t(j)] = 1;
    // A bound NLopt enforced itself needs no further run; it is kept for a run that carries it.
    added = added || j < m_ || boundsCarried;
  }
  return added;
}

bool RowScreen::extend(const double* x, std::vector<char>& keep, bool boundsCarried) {
  const bool added = add(x, keep, boundsCarried);
  if (added && ++rounds_ >= kMaxRounds) keep.assign(keep.size(), 1);
  return added;
}

void RowScreen::admit(const double* x, std::vector<char>& keep) {
  add(x, keep, true);
}

bool RowScreen::violatesLeftOut(const double* x, const std::vector<char>& keep, double tolerance,
                                bool boundsCarried) {
  return leftOut_ && evaluate(x) && violates(keep, false, tolerance, boundsCarried);
}

bool RowScreen::meetsCarried(const double* x, const std::vector<char>& keep, double tolerance,
                             bool boundsCarried) {
  return evaluate(x) && !violates(keep, true, tolerance, boundsCarried);
}

bool RowScreen::violates(const std::vector<char>& keep, bool carried, double tolerance,
                         bool boundsCarried) const {
  const auto rows = boundsCarried ? values_.size() : static_cast<Eigen::Index>(m_);
  for (Eigen::Index j = 0; j < rows; ++j) {
    if ((keep[std::size_t(j)] != 0) != carried) continue;
    if (!(values_[j] >= lower_[j] - tolerance && values_[j] <= upper_[j] + tolerance)) return true;
  }
  return false;
}

bool RowScreen::shouldRetry(const double* x, double tolerance) {
  if (!leftOut_) return false;
  leftOut_ = false;  // the retry carries every row
  if (!evaluate(x)) return true;
  for (Eigen::Index j = 0; j < values_.size(); ++j) {
    if (!(values_[j] >= lower_[j] - tolerance && values_[j] <= upper_[j] + tolerance)) return true;
  }
  return false;
}

}  // namespace pemo::solvers::detail
