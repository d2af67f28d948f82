#include "pemo/core/log.hpp"

#include <cstdio>
#include <iostream>

namespace pemo {
namespace {

// Length of the valid UTF-8 sequence starting at text[i], or 0 if there is none (stray
// continuation bytes, overlong forms, surrogates, beyond U+10FFFF, cut off at the end).
std::size_t utf8Length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t length = 0;
  unsigned char low = 0x80;  // allowed range of the second byte
  unsigned char high = 0xbf;
  if (lead >= 0xc2 && lead <= 0xdf) {
    length = 2;
  } else if (lead >= 0xe0 && lead <= 0xef) {
    length = 3;
    if (lead == 0xe0) low = 0xa0;
    if (lead == 0xed) high = 0x9f;
  } else if (lead >= 0xf0 && lead <= 0xf4) {
    length = 4;
    if (lead == 0xf0) low = 0x90;
    if (lead == 0xf4) high = 0x8f;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xbf) return 0;
  return length;
}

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
      const std::size_t length = utf8Length(message, i);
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
