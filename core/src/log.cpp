#include "pemo/core/log.hpp"

#include <cstdio>
#include <iostream>

namespace pemo {
namespace {

// Errors and warnings quote user input (YAML keys, file names, XML text), which may hold line
// breaks or terminal control bytes; escaping them keeps every diagnostic on one line, as the
// command-line contract promises.
std::string oneLine(const std::string& message) {
  std::string out;
  out.reserve(message.size());
  for (const char c : message) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if ((byte < 0x20 && c != '\t') || byte == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "\\x%02x", byte);
      out += code;
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

Log::Log(Verbosity verbosity) : Log(verbosity, std::cerr) {}

Log::Log(Verbosity verbosity, std::ostream& stream) : verbosity_(verbosity), stream_(&stream) {}

void Log::info(const std::string& message) {
  if (verbosity_ != Verbosity::Quiet) write("", message);
}

void Log::detail(const std::string& message) {
  if (verbosity_ == Verbosity::Verbose) write("", message);
}

void Log::warn(const std::string& message) {
  if (verbosity_ != Verbosity::Quiet) write("warning: ", oneLine(message));
}

void Log::progress(const std::string& message) {
  if (verbosity_ != Verbosity::Quiet) write("", message);
}

void Log::error(const std::string& message) {
  write("error: ", oneLine(message));
}

void Log::write(const char* prefix, const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  *stream_ << prefix << message << '\n' << std::flush;
}

}  // namespace pemo
