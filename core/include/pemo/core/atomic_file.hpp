#pragma once

#include <cstddef>
#include <string>

namespace pemo {

/// Writes `content` to `path` through a temporary file in the same folder and a rename, so a
/// reader never sees a half-written file and a crash leaves the old file (or none) in place.
/// The temporary name holds the process id and a counter, so concurrent writers never share one.
/// @throws pemo::IoError naming the path and the system's reason when it cannot be written.
void writeFileAtomically(const std::string& path, const std::string& content);

/// Creates or truncates `path` and writes all of `content` to it; on failure removes what was
/// written and throws pemo::IoError naming the path and the system's reason. Every file pemo
/// writes goes through here. Test seam: with PEMO_TEST_FAIL_WRITE=N in the environment, the
/// N-th call of the process (counting from 1) fails as if the disk were full (ENOSPC).
void writeWholeFile(const std::string& path, const std::string& content);

/// Reads a whole file; throws pemo::InputError naming the path when it is missing,
/// not a regular file, or larger than `maxBytes`.
std::string readTextFile(const std::string& path, std::size_t maxBytes = 16u << 20);

}  // namespace pemo
