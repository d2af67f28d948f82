#pragma once
/// @file urdf.hpp
/// URDF -> Model: fixed and locked joints merged into their parent bodies, actuators read from
/// `<transmission>` tags, everything validated with errors that name the file and the element.

#include <cstddef>
#include <string>

#include "pemo/multibody/load_options.hpp"
#include "pemo/multibody/model.hpp"

namespace pemo::multibody {

/// Largest URDF accepted [bytes]; bigger inputs are refused before parsing.
constexpr std::size_t kMaxUrdfBytes = 16u * 1024u * 1024u;

/// Loads the URDF file at @p path.
/// @throws pemo::InputError missing, unreadable or oversized file; bad options.
/// @throws pemo::ModelError invalid robot description (not XML, topology, numbers, inertias).
Model loadUrdf(const std::string& path, const LoadOptions& options = {});

/// Same as loadUrdf() for URDF text already in memory; @p sourceName names it in messages
/// and becomes Model::source.
Model loadUrdfString(const std::string& xml, const std::string& sourceName,
                     const LoadOptions& options = {});

}  // namespace pemo::multibody
