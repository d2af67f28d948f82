#include "model_arguments.hpp"

#include <cmath>
#include <cstdlib>

#include "pemo/core/error.hpp"

namespace pemo::app {
namespace {

std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) return parts;
    start = comma + 1;
  }
}

double parseFinite(const std::string& text, const std::string& option, const std::string& entry) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value)) {
    throw InputError(option + ": '" + entry + "' is not a finite number");
  }
  return value;
}

}  // namespace

std::map<std::string, double> parseJointValues(const std::string& text, const std::string& option) {
  std::map<std::string, double> values;
  if (text.empty()) return values;
  for (const std::string& entry : splitCommas(text)) {
    const std::size_t eq = entry.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError(option + ": '" + entry + "' is not of the form joint=value");
    }
    const std::string name = entry.substr(0, eq);
    if (!values.emplace(name, parseFinite(entry.substr(eq + 1), option, entry)).second) {
      throw InputError(option + ": joint '" + name + "' is given twice");
    }
  }
  return values;
}

std::vector<std::string> parseNameList(const std::string& text, const std::string& option) {
  if (text.empty()) return {};
  std::vector<std::string> names = splitCommas(text);
  for (const std::string& name : names) {
    if (name.empty()) throw InputError(option + ": empty joint name in '" + text + "'");
  }
  return names;
}

Eigen::Vector3d parseVector3(const std::string& text, const std::string& option) {
  const std::vector<std::string> parts = splitCommas(text);
  if (parts.size() != 3)
    throw InputError(option + ": expected three numbers x,y,z, got '" + text + "'");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v(i) = parseFinite(parts[static_cast<std::size_t>(i)], option, text);
  return v;
}

multibody::LoadOptions ModelArguments::toLoadOptions() const {
  multibody::LoadOptions options;
  options.locked = parseJointValues(lock, "--lock");
  options.activeJoints = parseNameList(active, "--active");
  if (!gravity.empty()) options.gravity = parseVector3(gravity, "--gravity");
  options.requirePhysicalInertia = !allowNonphysicalInertia;
  return options;
}

void addModelArguments(CLI::App& cmd, ModelArguments& args, bool withActive) {
  cmd.add_option("urdf", args.urdf, "Robot description (URDF file)")->required()->type_name("URDF");
  cmd.add_option("--lock", args.lock, "Joints held fixed, e.g. finger_joint=0,trunk=0.3")
      ->type_name("J=V,...");
  if (withActive) {
    cmd.add_option("--active", args.active,
                   "Joints that move (others are held at 0 or the nearer limit)")
        ->type_name("J,...");
  }
  cmd.add_option("--gravity", args.gravity, "Gravity in the root frame [m/s^2], default 0,0,-9.81")
      ->type_name("GX,GY,GZ");
  cmd.add_flag("--allow-nonphysical-inertia", args.allowNonphysicalInertia,
               "Accept moving bodies whose inertia breaks the triangle inequality");
}

}  // namespace pemo::app
