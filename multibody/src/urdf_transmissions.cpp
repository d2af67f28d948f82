#include "urdf_transmissions.hpp"

#include <tinyxml.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "pemo/core/error.hpp"
#include "pemo/core/log.hpp"
#include "urdf_text.hpp"

namespace pemo::multibody::detail {
namespace {

std::vector<const TiXmlElement*> children(const TiXmlElement& parent, const char* tag) {
  std::vector<const TiXmlElement*> out;
  for (const TiXmlElement* e = parent.FirstChildElement(tag); e != nullptr;
       e = e->NextSiblingElement(tag)) {
    out.push_back(e);
  }
  return out;
}

double parseNumber(const char* text, const std::string& what) {
  if (text != nullptr) {
    char* end = nullptr;
    const double value = std::strtod(text, &end);
    while (end != nullptr && (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r')) ++end;
    if (end != text && end != nullptr && *end == '\0' && std::isfinite(value)) return value;
  }
  throw ModelError(what + " is not a finite number" +
                   (text ? std::string(" ('") + text + "')" : std::string()));
}

// A gear ratio may be written in several places (ROS puts mechanicalReduction in <actuator>,
// older files in <joint> or <transmission>, Drake adds drake:gear_ratio); all must agree.
void collectRatio(const TiXmlElement* where, std::optional<double>& ratio,
                  const std::string& context) {
  if (where == nullptr) return;
  std::vector<double> found;
  if (const TiXmlElement* e = where->FirstChildElement("mechanicalReduction")) {
    found.push_back(parseNumber(e->GetText(), context + ": <mechanicalReduction>"));
  }
  if (const TiXmlElement* e = where->FirstChildElement("drake:gear_ratio")) {
    found.push_back(parseNumber(e->Attribute("value"), context + ": <drake:gear_ratio value>"));
  }
  for (double value : found) {
    if (ratio && *ratio != value) {
      throw ModelError(context + ": conflicting gear ratios " + number(*ratio) + " and " +
                       number(value));
    }
    ratio = value;
  }
}

void collectRotor(const TiXmlElement* where, std::optional<double>& inertia,
                  const std::string& context) {
  if (where == nullptr) return;
  if (const TiXmlElement* e = where->FirstChildElement("drake:rotor_inertia")) {
    const double value =
        parseNumber(e->Attribute("value"), context + ": <drake:rotor_inertia value>");
    if (inertia && *inertia != value) {
      throw ModelError(context + ": conflicting rotor inertias");
    }
    inertia = value;
  }
}

}  // namespace

std::map<std::string, TransmissionDrive> readTransmissions(const TiXmlElement& robot,
                                                           const std::string& source, Log* log) {
  std::map<std::string, TransmissionDrive> drives;
  for (const TiXmlElement* t : children(robot, "transmission")) {
    const char* nameText = t->Attribute("name");
    const std::string name = nameText ? nameText : "";
    const auto joints = children(*t, "joint");
    const auto actuators = children(*t, "actuator");
    if (joints.size() != 1 || actuators.size() > 1) {
      if (log) {
        log->warn(source + ": transmission " + inQuotes(name) +
                  " couples several joints or actuators; its gear ratios are ignored");
      }
      continue;
    }
    const char* jointText = joints.front()->Attribute("name");
    if (jointText == nullptr || *jointText == '\0') {
      throw ModelError(source + ": transmission '" + name + "' has a <joint> without a name");
    }
    const std::string joint = jointText;
    const std::string context = source + ": transmission '" + name + "' of joint '" + joint + "'";

    TransmissionDrive drive;
    drive.transmission = name;
    collectRatio(t, drive.gearRatio, context);
    collectRatio(joints.front(), drive.gearRatio, context);
    collectRotor(t, drive.rotorInertia, context);
    if (!actuators.empty()) {
      collectRatio(actuators.front(), drive.gearRatio, context);
      collectRotor(actuators.front(), drive.rotorInertia, context);
    }
    if (drive.gearRatio && *drive.gearRatio == 0.0) {
      throw ModelError(context + ": gear ratio is 0; the rotor would not follow the joint");
    }
    if (drive.rotorInertia && *drive.rotorInertia < 0.0) {
      throw ModelError(context + ": rotor inertia " + number(*drive.rotorInertia) + " is negative");
    }
    const auto [it, inserted] = drives.emplace(joint, drive);
    if (!inserted) {
      throw ModelError(source + ": joint '" + joint + "' is driven by two transmissions ('" +
                       it->second.transmission + "' and '" + name + "')");
    }
  }
  return drives;
}

}  // namespace pemo::multibody::detail
