#pragma once

/// @file run_control.hpp
/// What every phase of a run checks: a SIGINT/SIGTERM that asks pemo to stop, the wall-time
/// budget, and the name of the work in progress for an out-of-memory message.

#include <stdexcept>
#include <string>

namespace pemo::app {

/// Installs handlers for SIGINT and SIGTERM. The first signal only sets a flag, which the
/// solver's iteration callback, the wait for a result folder's lock and the figure runner poll;
/// a second one ends pemo at once (the default action). Installed by the commands that write a
/// result (solve, paper); the others end on the first signal as before.
void installInterruptHandlers();

/// The signal received (SIGINT or SIGTERM), or 0.
int interruptSignal();

/// "SIGINT" or "SIGTERM".
std::string signalName(int signal);

/// Test seam: raises SIGTERM itself when the environment has PEMO_TEST_SIGNAL_AT=`phase`
/// (phases: "load" after the problem is loaded, "solve" at the first iteration, "write" after
/// trajectory.csv is staged, "figures" while gnuplot runs).
void testSignalAt(const char* phase);

/// Test seam: when the environment has PEMO_TEST_STALL_AT=`iteration`, the iteration callback
/// of that iteration never returns, as a backend step that does not return to pemo.
void testStallAt(int iteration);

/// Test seam: with PEMO_TEST_COMMIT_DELAY=S in the environment, sleeps S seconds where the staged
/// result is about to be renamed into place (the window the wall-time watchdog must not cut).
void testCommitDelay();

/// Names what the run is building now (with its size), for the one-line error when memory runs
/// out: "sampling the dense grid (100001 points x 34 columns, 27 MiB)".
void setActivity(std::string what);
const std::string& activity();

/// Seconds since pemo started.
double runElapsed();

/// Thrown when a signal arrives while a result is being written; the previous result stays.
class InterruptedWrite : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws InterruptedWrite naming `dir` if a signal has arrived.
void throwIfInterrupted(const std::string& dir);

}  // namespace pemo::app
