#include "pemo/core/log.hpp"

#include <iostream>

namespace pemo {

Log::Log(Verbosity verbosity) : Log(verbosity, std::cerr) {}

Log::Log(Verbosity verbosity, std::ostream& stream) : verbosity_(verbosity), stream_(&stream) {}

void Log::info(const std::string& message) {
  if (verbosity_ != Verbosity::Quiet) write("", message);
}

void Log::detail(const std::string& message) {
  if (verbosity_ == Verbosity::Verbose) write("", message);
}

void Log::warn(const std::string& message) {
  if (verbosity_ != Verbosity::Quiet) write("warning: ", message);
}

void Log::progress(const std::string& message) {
  if (verbosity_ != Verbosity::Quiet) write("", message);
}

void Log::error(const std::string& message) {
  write("error: ", message);
}

void Log::write(const char* prefix, const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  *stream_ << prefix << message << '\n' << std::flush;
}

}  // namespace pemo
