#pragma once

/// @file example_files.hpp
/// Where the shipped example problems are: next to an installed pemo, or in the source tree
/// pemo was built from.

#include <optional>
#include <string>

namespace pemo::app {

/// The folder `examples/<name>`: first `<exe dir>/../share/pemo/examples/<name>` (installed),
/// then the source tree's (PEMO_SOURCE_EXAMPLES_DIR); nullopt if neither exists.
std::optional<std::string> findExampleDir(const std::string& name);

}  // namespace pemo::app
