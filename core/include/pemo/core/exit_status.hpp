#pragma once

#include <exception>

#include "pemo/core/error.hpp"

namespace pemo {

/// Exit status of the pemo command line tool (DESIGN.md, command-line contract).
enum class ExitStatus : int {
  Solved = 0,        ///< the command did what was asked (a solve reached a solution)
  NotSolved = 1,     ///< the solver stopped without a solution; results are still written
  InvalidInput = 2,  ///< bad input: the message names the file and the offending item
  Internal = 3,      ///< a bug, or memory ran out (the message says what was being built)
  OutputError = 4,   ///< an output could not be written; the previous result is intact
};

/// Exit status for an error category: user-fixable problems are 2, I/O failures 4,
/// everything else 3.
ExitStatus exitStatusFor(ErrorCategory category);

/// Exit status for any exception caught at the top of a command.
ExitStatus exitStatusFor(const std::exception& error);

}  // namespace pemo
