#pragma once
// Drive data from URDF <transmission> elements, which urdfdom does not parse.

#include <map>
#include <optional>
#include <string>

class TiXmlElement;

namespace pemo {
class Log;
}

namespace pemo::multibody::detail {

/// What one transmission says about its joint; unset fields are absent from the file.
struct TransmissionDrive {
  std::string transmission;            ///< name of the <transmission>, for messages
  std::optional<double> gearRatio;     ///< mechanicalReduction or drake:gear_ratio [-]
  std::optional<double> rotorInertia;  ///< drake:rotor_inertia [kg m^2]
};

/// Reads every single-joint transmission under @p robot, keyed by joint name. Transmissions
/// coupling several joints (differential wrists) cannot be one rotor per joint: they are
/// skipped with a warning to @p log (may be null).
/// Throws pemo::ModelError for malformed numbers, conflicting ratios, a zero ratio, a negative
/// rotor inertia, or two transmissions driving one joint.
std::map<std::string, TransmissionDrive> readTransmissions(const TiXmlElement& robot,
                                                           const std::string& source, Log* log);

}  // namespace pemo::multibody::detail
