#pragma once

#include <iosfwd>
#include <mutex>
#include <string>

namespace pemo {

/// How much the command line tool tells the user while it works.
enum class Verbosity { Quiet, Normal, Verbose };

/// Progress and diagnostics for people, never data: everything goes to one stream (stderr by
/// default) so stdout stays clean for JSON and other machine-read output.
class Log {
 public:
  explicit Log(Verbosity verbosity = Verbosity::Normal);
  Log(Verbosity verbosity, std::ostream& stream);

  Verbosity verbosity() const { return verbosity_; }
  void setVerbosity(Verbosity verbosity) { verbosity_ = verbosity; }

  /// A normal message ("wrote out/summary.json"); hidden when quiet.
  void info(const std::string& message);
  /// Detail for `--verbose` only.
  void detail(const std::string& message);
  /// Shown unless quiet, prefixed "warning: "; line breaks, control bytes and invalid UTF-8 in
  /// `message` are escaped (\\n, \\r, \\xNN), so a warning is one line of valid UTF-8
  /// whatever input it quotes.
  void warn(const std::string& message);
  /// One line of progress of long work (solver iterations); hidden when quiet.
  void progress(const std::string& message);
  /// Always shown, prefixed "error: ", escaped to one line like warn().
  void error(const std::string& message);

 private:
  void write(const char* prefix, const std::string& message);

  Verbosity verbosity_;
  std::ostream* stream_;
  std::mutex mutex_;  // keeps lines whole when several solves report at once
};

}  // namespace pemo
