#pragma once
// Checks of the raw URDF XML that urdfdom skips or reports only to its console.

#include <string>

class TiXmlElement;

namespace pemo::multibody::detail {

/// Throws pemo::ModelError naming the element unless the links and joints under @p robot form
/// one tree (unique names, exactly one root, no link with two parents, no self-loop or cycle),
/// every joint has a supported type, and every number pemo reads is finite.
void checkTopology(const TiXmlElement& robot, const std::string& source);

}  // namespace pemo::multibody::detail
