#include "pemo/core/log.hpp"

#include <cstdio>
#include <iostream>

#include "pemo/core/utf8.hpp"

namespace pemo {
namespace {

// Errors and warnings quote user input (YAML keys, file names, XML text, bytes of a binary
// file), which may hold line breaks, terminal control bytes or invalid UTF-8; escaping them
// keeps every diagnostic one line of valid UTF-8, as the command-line contract promises and
// as tools that read stderr as text need.
std::string oneLine(const std::string& message) {
  std::string out;
  out.reserve(message.size());
  const auto escape = [&out](unsigned char byte) {
    char code[8];
    std::snprintf(code, sizeof code, "\\x%02x", byte);
    out += code;
  };
  for (std::size_t i = 0; i < message.size();) {
    const char c = message[i];
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if ((byte < 0x20 && c != '\t') || byte == 0x7f) {
      escape(byte);
    } else if (byte >= 0x80) {
      const std::size_t length = utf8SequenceLength(message, i);
      if (length == 0) {
        escape(byte);
      } else {
        out.append(message, i, length);
        i += length;
        continue;
      }
    } else {
      out += c;
    }
    ++i;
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
