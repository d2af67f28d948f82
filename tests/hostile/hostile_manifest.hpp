#pragma once
// The table of hostile inputs (manifest.txt), read once for the parameterized CLI test.

#include <ostream>
#include <string>
#include <vector>

namespace pemo::test {

/// One line of manifest.txt.
struct HostileCase {
  std::string file;               ///< relative to tests/hostile, or "@generator" (see generated)
  bool generated = false;         ///< file names a generator of hostile_generators.hpp
  std::vector<std::string> args;  ///< pemo's arguments with {file}, {out}, {bad_plugins}
  std::string expected;           ///< a piece of the one-line message
  std::string name;               ///< ctest-friendly name: the file with [^A-Za-z0-9] -> '_'
};

/// gtest (and so ctest's test list) shows a case as its file.
inline void PrintTo(const HostileCase& c, std::ostream* os) {
  *os << (c.generated ? "@" : "") << c.file;
}

/// Cases of `manifest` in order; throws std::runtime_error naming the line of a malformed one.
std::vector<HostileCase> readHostileManifest(const std::string& manifest);

}  // namespace pemo::test
