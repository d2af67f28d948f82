#pragma once

/// @file mesh_files.hpp
/// Mesh files named by a URDF: where `package://` and relative names point, and STL triangles.

#include <string>
#include <vector>

namespace pemo::app {

/// Folders searched for `package://NAME/rest`: @p extra first, then the entries of
/// PEMO_PACKAGE_PATH, then of ROS_PACKAGE_PATH (both colon-separated).
std::vector<std::string> packageRoots(const std::vector<std::string>& extra);

/// The file a URDF mesh name points to, or "" when there is none: `package://NAME/rest` is
/// ROOT/NAME/rest, or ROOT/rest when ROOT's own name is NAME, for the first root of @p roots
/// that has it; `file://` names are absolute; other names are relative to @p urdfDir.
std::string resolveMeshFile(const std::string& name, const std::string& urdfDir,
                            const std::vector<std::string>& roots);

/// Largest mesh file read [bytes].
constexpr std::size_t kMaxMeshBytes = 64u << 20;

/// Triangles of a binary or ASCII STL file: 9 coordinates per triangle, in the file's units.
/// @throws pemo::InputError when the file is unreadable, too large or not STL.
std::vector<float> readStl(const std::string& path);

}  // namespace pemo::app
