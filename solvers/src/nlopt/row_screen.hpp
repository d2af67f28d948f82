#pragma once

#include <vector>

#include <Eigen/Core>

#include "pemo/solvers/evaluator.hpp"

namespace pemo::solvers::detail {

/// Which two-sided inequality rows an NLopt run carries. SLSQP's subproblem costs grow with the
/// row count, and on a trajectory most rows (a torque or velocity at one sample) stay far inside
/// their range. A two-sided row is carried when it has used more than (1 - margin) of its half
/// width towards either bound; one-sided rows and equalities always are. After a run, the rows
/// left out are checked at its final point: those that came within the margin join, and the run
/// goes on from that point (restarting from x0 instead took more iterations, docs/solvers.md).
/// A row still left out at the end lies strictly inside its range, so its
/// multiplier is zero and the final point is a KKT point of the full problem too. A run that
/// ends infeasible after rows joined (SLSQP can stop on ftol there) is not the answer: the solve
/// then starts again from x0 with every row (shouldRetry). Rows are numbered: the m rows of c,
/// then the n variable bounds, which are rows only in a run whose VariableMap is not the
/// identity (ConstraintRows); in the others NLopt enforces them itself.
class RowScreen {
 public:
  /// margin in (0, 1]; 0 switches screening off (every row is carried).
  RowScreen(Evaluator& evaluator, double margin);

  /// The rows to carry from the start x (all of them when c(x) cannot be evaluated).
  std::vector<char> start(const double* x);

  /// Adds the rows that x brings within the margin (all of them when c(x) cannot be evaluated);
  /// false when there are none among the rows of c, or among the variable bounds when the run
  /// carried them as rows (boundsCarried). After a few rounds every row is carried, so a loop
  /// over it ends.
  bool extend(const double* x, std::vector<char>& keep, bool boundsCarried);

  /// Adds the rows that x brings within the margin, as extend does, but counts no round: for a
  /// run that ends on the way (a rebuilt variable map) and goes on anyway. The round cap would
  /// otherwise carry every row after three rebuilds, and every QP after them would be over all.
  void admit(const double* x, std::vector<char>& keep);

  /// True when x violates a row that `keep` leaves out by more than `tolerance`: a row of c, or
  /// a variable bound when the run carries the bounds as rows (boundsCarried). False when c(x)
  /// cannot be evaluated (the Evaluator then stops the run).
  bool violatesLeftOut(const double* x, const std::vector<char>& keep, double tolerance,
                       bool boundsCarried);

  /// True when rows were left out and x violates a row by more than `tolerance` (or c(x) cannot
  /// be evaluated): the solve should start again from x0 with every row carried.
  bool shouldRetry(const double* x, double tolerance);

  /// True when x meets every row that `keep` carries to `tolerance`, the variable bounds too
  /// when the run carries them as rows (boundsCarried). False when c(x) cannot be evaluated.
  bool meetsCarried(const double* x, const std::vector<char>& keep, double tolerance,
                    bool boundsCarried);

 private:
  bool evaluate(const double* x);  // values_ at x; false when c(x) cannot be evaluated
  bool screened(int row) const;
  bool near(int row) const;
  // Adds the rows near x (all when c(x) cannot be evaluated); true when one of them is a row of
  // c, or a bound with boundsCarried.
  bool add(const double* x, std::vector<char>& keep, bool boundsCarried);
  // True when a row of values_ that `keep` marks as `carried` lies beyond a bound by more than
  // tolerance (only the rows of c unless boundsCarried).
  bool violates(const std::vector<char>& keep, bool carried, double tolerance,
                bool boundsCarried) const;

  Evaluator& evaluator_;
  double margin_;
  int m_;
  Eigen::VectorXd values_, lower_, upper_;  // rows of c, then the variables
  int rounds_ = 0;
  bool leftOut_ = false;
};

}  // namespace pemo::solvers::detail
