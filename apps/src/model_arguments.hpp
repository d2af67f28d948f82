#pragma once
// Parsing of the joint-valued command-line options shared by `pemo inspect` and `pemo dynamics`
// ("j1=0.5,j2=-1", "j1,j2", "gx,gy,gz").

#include <CLI/CLI.hpp>
#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

#include "pemo/multibody/load_options.hpp"

namespace pemo::app {

/// "name=value,name=value" -> map. Throws pemo::InputError naming @p option and the bad entry
/// (missing '=', empty name, a value that is not a finite number, a name given twice).
std::map<std::string, double> parseJointValues(const std::string& text, const std::string& option);

/// "a,b,c" -> names, in order; empty entries are errors.
std::vector<std::string> parseNameList(const std::string& text, const std::string& option);

/// "x,y,z" -> vector of three finite numbers.
Eigen::Vector3d parseVector3(const std::string& text, const std::string& option);

/// The URDF-loading options both commands offer, as typed by the user.
struct ModelArguments {
  std::string urdf;
  std::string lock;     ///< --lock j=v,...
  std::string active;   ///< --active j,... (inspect only)
  std::string gravity;  ///< --gravity gx,gy,gz
  bool allowNonphysicalInertia = false;
  /// LoadOptions from the typed text; throws pemo::InputError on malformed lists.
  multibody::LoadOptions toLoadOptions() const;
};

/// Adds the URDF positional and --lock, --gravity, --allow-nonphysical-inertia (and --active
/// when @p withActive) to @p cmd, writing into @p args.
void addModelArguments(CLI::App& cmd, ModelArguments& args, bool withActive);

}  // namespace pemo::app
