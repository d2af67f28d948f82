#include "pemo/core/error.hpp"

#include "pemo/core/exit_status.hpp"

namespace pemo {

const char* toString(ErrorCategory category) {
  switch (category) {
    case ErrorCategory::Model:
      return "model";
    case ErrorCategory::Input:
      return "input";
    case ErrorCategory::Plugin:
      return "plugin";
    case ErrorCategory::Solver:
      return "solver";
    case ErrorCategory::Io:
      return "io";
    case ErrorCategory::Internal:
      return "internal";
  }
  return "internal";
}

ExitStatus exitStatusFor(ErrorCategory category) {
  switch (category) {
    case ErrorCategory::Model:
    case ErrorCategory::Input:
    case ErrorCategory::Plugin:
      return ExitStatus::InvalidInput;
    case ErrorCategory::Io:
      return ExitStatus::OutputError;
    case ErrorCategory::Solver:
    case ErrorCategory::Internal:
      return ExitStatus::Internal;
  }
  return ExitStatus::Internal;
}

ExitStatus exitStatusFor(const std::exception& error) {
  if (const auto* known = dynamic_cast<const Error*>(&error))
    return exitStatusFor(known->category());
  return ExitStatus::Internal;
}

}  // namespace pemo
