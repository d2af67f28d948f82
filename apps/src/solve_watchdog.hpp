#pragma once

/// @file solve_watchdog.hpp
/// A wall-time limit that holds while a backend step never returns to pemo (Ipopt's first
/// factorization, SLSQP's dense QP on a large model): the solve runs in a child process, which
/// reports every iterate through memory shared with the parent; at the limit, if the child is
/// still solving, the parent kills it and writes the result itself from the last iterate. A
/// child process rather than a thread because a stuck backend thread cannot be stopped: it would
/// keep a core, its memory and whatever locks it holds while the result is written.

#include <sys/types.h>

#include <atomic>
#include <mutex>

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/solvers/solver_options.hpp"

namespace pemo::app {

class SolveWatchdog {
 public:
  /// Maps the shared record for iterates of up to `capacity` variables of each of `starts`
  /// starts (IterationInfo::start).
  explicit SolveWatchdog(int capacity, int starts = 1);
  ~SolveWatchdog();
  SolveWatchdog(const SolveWatchdog&) = delete;
  SolveWatchdog& operator=(const SolveWatchdog&) = delete;

  /// How the supervised run ended, in the parent.
  enum class Outcome {
    Finished,   ///< the child solved and wrote; its exit status is exitStatus()
    Stopped,    ///< still solving at `stopAt`: killed; the parent writes the result
    WriteLate,  ///< still writing at `endAt`: killed; the previous result stays
  };

  /// Forks. Returns true in the child, which goes on to solve and write. In the parent it
  /// returns false once the child has ended, forwarding SIGINT and SIGTERM to it meanwhile, or
  /// killed it: when it is still solving at runElapsed() = `stopAt`, or writing at `endAt` [s].
  /// A child that dies of a signal is re-raised in the parent, so pemo ends as the child did.
  /// @throws pemo::Error (category Internal: exit status 3) when fork fails.
  bool forkSolver(double stopAt, double endAt);

  /// Child: keeps info.x (at most capacity entries; none: nothing kept) with its objective and
  /// violation as the last iterate of start info.start; thread-safe, allocation-free. An
  /// iteration > 0 counts as one more (iteration 0 is a backend's starting point).
  void record(const solvers::IterationInfo& info);
  /// Child: the solve has returned; from now on the child writes the result.
  void markWriting();
  /// Child: the staged result is being renamed into place (true) or that is done (false). The
  /// parent does not stop or kill it meanwhile, so OUTDIR is never left half exchanged.
  void markCommitting(bool committing);

  Outcome outcome() const { return outcome_; }
  int exitStatus() const { return exitStatus_; }
  /// An iterate recorded by the child, and the start that reported it.
  struct Iterate {
    Eigen::VectorXd x;  ///< empty: no start reported one
    int start = 0;
  };
  /// Parent, after Stopped: of the starts' last iterates the one of least objective among
  /// those violating no constraint by more than `tolerance` (absolute), else the least
  /// violated; and the iterations the child had counted over all starts.
  Iterate bestIterate(double tolerance) const;
  int iterations() const;

 private:
  struct Shared;
  Shared* shared_ = nullptr;
  std::size_t bytes_ = 0;
  int capacity_ = 0;
  int starts_ = 1;
  std::mutex recording_;  // several starts may report at once
  Outcome outcome_ = Outcome::Finished;
  pid_t child_ = 0;  // a killed child not yet reaped
  int exitStatus_ = 0;

  struct StartRecord;
  StartRecord* record(int start) const;
  double* slot(int start, int index) const;
  void supervise(pid_t child, int before, double stopAt, double endAt);
};

}  // namespace pemo::app
