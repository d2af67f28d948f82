#pragma once
// Hostile inputs too big to commit, written at test time.

#include <string>

namespace pemo::test {

/// Writes the input `name` (a file name from manifest.txt, e.g. "links_100k.urdf") into `dir`
/// and returns its path; throws std::runtime_error for an unknown name.
std::string generateHostileInput(const std::string& name, const std::string& dir);

}  // namespace pemo::test
