#pragma once

#include <stdexcept>
#include <string>

namespace pemo {

/// What went wrong, coarsely: decides the exit status and lets callers react by kind.
enum class ErrorCategory {
  Model,     ///< the robot description is unusable (URDF content, inertias, topology)
  Input,     ///< a file, option or value given by the user is invalid
  Plugin,    ///< a cost plugin could not be found, loaded, created or evaluated
  Solver,    ///< a solver backend failed in a way that is not a normal solve status
  Io,        ///< an output could not be written (disk full, read-only, no permission)
  Internal,  ///< a bug in pemo
};

/// Name of a category as printed in messages ("model", "input", ...).
const char* toString(ErrorCategory category);

/// Base of every error pemo throws on purpose. The message is one line that names the file and
/// the offending element, so a user can fix the input without reading code.
class Error : public std::runtime_error {
 public:
  Error(ErrorCategory category, const std::string& message)
      : std::runtime_error(message), category_(category) {}
  ErrorCategory category() const noexcept { return category_; }

 private:
  ErrorCategory category_;
};

/// The robot model is invalid.
class ModelError : public Error {
 public:
  explicit ModelError(const std::string& message) : Error(ErrorCategory::Model, message) {}
};

/// A file, option or value given by the user is invalid.
class InputError : public Error {
 public:
  explicit InputError(const std::string& message) : Error(ErrorCategory::Input, message) {}
};

/// A cost plugin failed to load or to evaluate.
class PluginError : public Error {
 public:
  explicit PluginError(const std::string& message) : Error(ErrorCategory::Plugin, message) {}
};

/// Writing an output failed for a reason of the file system, not of the input: the message
/// names the file and the system's reason (e.g. "No space left on device").
class IoError : public Error {
 public:
  explicit IoError(const std::string& message) : Error(ErrorCategory::Io, message) {}
};

/// A solver backend failed outside its normal status reporting.
class SolverError : public Error {
 public:
  explicit SolverError(const std::string& message) : Error(ErrorCategory::Solver, message) {}
};

}  // namespace pemo
