#include "row_screen.hpp"

#include <cmath>

namespace pemo::solvers::detail {

namespace {
// Rounds after which every row is carried. On the paper's problems one round adds what is
// needed (docs/solvers.md); the cap keeps a pathological problem from looping.
constexpr int kMaxRounds = 3;
}  // namespace

RowScreen::RowScreen(Evaluator& evaluator, double margin)
    : evaluator_(evaluator), margin_(margin), c_(evaluator.numConstraints()) {}

bool RowScreen::screened(int row) const {
  const double lower = evaluator_.constraintLower()[row];
  const double upper = evaluator_.constraintUpper()[row];
  return margin_ > 0.0 && std::isfinite(lower) && std::isfinite(upper) && lower < upper;
}

bool RowScreen::near(int row) const {
  const double lower = evaluator_.constraintLower()[row];
  const double upper = evaluator_.constraintUpper()[row];
  const double halfWidth = 0.5 * (upper - lower);
  return !(std::fabs(c_[row] - 0.5 * (upper + lower)) <= (1.0 - margin_) * halfWidth);
}

std::vector<char> RowScreen::start(const double* x) {
  const int m = evaluator_.numConstraints();
  std::vector<char> keep(static_cast<std::size_t>(m), 1);
  if (m == 0 || !evaluator_.constraints(x, c_.data())) return keep;
  for (int j = 0; j < m; ++j) {
    keep[std::size_t(j)] = !screened(j) || near(j);
    leftOut_ = leftOut_ || !keep[std::size_t(j)];
  }
  return keep;
}

bool RowScreen::extend(const double* x, std::vector<char>& keep) {
  const int m = evaluator_.numConstraints();
  bool added = false;
  const bool evaluated = m > 0 && evaluator_.constraints(x, c_.data());
  for (int j = 0; j < m; ++j) {
    if (keep[std::size_t(j)] || (evaluated && !near(j))) continue;
    keep[std::size_t(j)] = 1;
    added = true;
  }
  if (added && ++rounds_ >= kMaxRounds) keep.assign(keep.size(), 1);
  return added;
}

bool RowScreen::shouldRetry(const double* x, double tolerance) {
  if (!leftOut_) return false;
  leftOut_ = false;  // the retry carries every row
  if (!evaluator_.constraints(x, c_.data())) return true;
  const Eigen::VectorXd& lower = evaluator_.constraintLower();
  const Eigen::VectorXd& upper = evaluator_.constraintUpper();
  for (int j = 0; j < evaluator_.numConstraints(); ++j) {
    if (!(c_[j] >= lower[j] - tolerance && c_[j] <= upper[j] + tolerance)) return true;
  }
  return false;
}

}  // namespace pemo::solvers::detail
