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

/// Deepest XML element nesting accepted, checked by a scan before parsing. TinyXML and urdfdom
/// recurse once per level, so about 30k nested elements overflow an 8 MiB stack; a URDF needs
/// fewer than 10 levels (robot, link, visual, geometry, mesh).
constexpr int kMaxUrdfNesting = 100;

/// Most `<link>` elements accepted (robots have tens to hundreds): refused before urdfdom
/// parses the text a second time.
constexpr int kMaxUrdfLinks = 10000;

/// Largest magnitude of a number pemo reads from a URDF (origins, axes, masses, inertias,
/// limits, mimic factors). Larger finite values such as 1e308 are no physical robot's and
/// overflow to infinity in the products of the dynamics (m d^2, inertia sums).
constexpr double kMaxUrdfMagnitude = 1e9;

/// Loads the URDF file at @p path.
/// @throws pemo::InputError missing, unreadable or oversized file; bad options.
/// @throws pemo::ModelError invalid robot description (not XML, topology, numbers, inertias).
Model loadUrdf(const std::string& path, const LoadOptions& options = {});

/// Same as loadUrdf() for URDF text already in memory; @p sourceName names it in messages
/// and becomes Model::source.
Model loadUrdfString(const std::string& xml, const std::string& sourceName,
                     const LoadOptions& options = {});

}  // namespace pemo::multibody
