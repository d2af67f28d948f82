#pragma once

#include <string>
#include <vector>

namespace pemo::test {

/// What a finished command printed and returned.
struct CommandResult {
  int exitStatus = -1;
  std::string out;  ///< standard output
  std::string err;  ///< standard error
};

/// Runs the built pemo binary with `args` (each shell-quoted), in `workDir` when given, after
/// `shellPrefix` (shell text such as "ulimit -v 300000 && " or "VAR=value "). Safe to call
/// from several threads at once.
CommandResult runPemo(const std::vector<std::string>& args, const std::string& workDir = "",
                      const std::string& shellPrefix = "");

/// Runs `program` (looked up in PATH) with `args` the same way.
CommandResult runCommand(const std::string& program, const std::vector<std::string>& args,
                         const std::string& workDir = "", const std::string& shellPrefix = "");

/// Number of lines in `text` (a trailing newline does not start a new line).
int lineCount(const std::string& text);

}  // namespace pemo::test
