#pragma once

#include <string>

namespace pemo {

/// Writes `content` to `path` through a temporary file in the same folder and a rename, so a
/// reader never sees a half-written file and a crash leaves the old file (or none) in place.
/// Throws pemo::InputError naming the path when the folder is not writable.
void writeFileAtomically(const std::string& path, const std::string& content);

/// Reads a whole file; throws pemo::InputError naming the path when it is missing,
/// not a regular file, or larger than `maxBytes`.
std::string readTextFile(const std::string& path, std::size_t maxBytes = 16u << 20);

}  // namespace pemo
