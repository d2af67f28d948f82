#pragma once

/// @file child_process.hpp
/// A helper program (gnuplot) run as a child that cannot outlive pemo or its time budget.

#include <functional>
#include <string>
#include <vector>

namespace pemo::app {

/// How a child run ended.
struct ChildOutcome {
  int startErrno = 0;          ///< fork or exec failed with this errno (ENOENT: no such program)
  const char* startStep = "";  ///< "fork" or "exec" when startErrno is set
  bool timedOut = false;       ///< killed at the deadline
  bool stopped = false;        ///< killed because `stop` returned true
  bool exited = false;         ///< exited by itself, with exitCode
  int exitCode = -1;
  std::string output;  ///< stdout and stderr together, the first 64 KiB
  bool ok() const { return exited && exitCode == 0; }
};

/// Runs `argv` (argv[0] looked up in PATH) in `workDir` with `input` on its standard input, for
/// at most `timeoutSeconds`, polling `stop` every 0.1 s. The child gets SIGKILL when the time is
/// up, when `stop` says so, and when pemo dies (PR_SET_PDEATHSIG), so no child outlives pemo.
ChildOutcome runChild(const std::vector<std::string>& argv, const std::string& workDir,
                      const std::string& input, double timeoutSeconds,
                      const std::function<bool()>& stop);

}  // namespace pemo::app
