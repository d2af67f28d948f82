#pragma once
/// @file
/// The parameters a cost plugin declares (cost_abi.h's pemo_cost_parameter, ABI 2) and the
/// check of a problem file's cost.parameters against them.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pemo/tasks/cost_abi.h"

namespace pemo::tasks {

enum class CostParameterType {
  Number = PEMO_COST_PARAM_NUMBER,
  Integer = PEMO_COST_PARAM_INTEGER,
  Boolean = PEMO_COST_PARAM_BOOLEAN,
  String = PEMO_COST_PARAM_STRING,
  Numbers = PEMO_COST_PARAM_NUMBERS,
  Strings = PEMO_COST_PARAM_STRINGS,
};

/// "number", "integer", "boolean", "string", "numbers", "strings".
const char* toString(CostParameterType type);

struct CostParameter {
  std::string name;
  CostParameterType type = CostParameterType::Number;
  /// JSON text of the default; "null" when the plugin derives it; empty when required.
  std::optional<std::string> defaultJson;
  std::string doc;  ///< one line
};

/// The @p count declarations at @p table of plugin @p label, copied and checked: names present
/// and distinct, known types, docs present, defaults valid JSON of their type.
/// @throws pemo::PluginError naming the plugin and the parameter.
std::vector<CostParameter> declaredParameters(const std::string& label,
                                              const pemo_cost_parameter* table, uint32_t count);

/// Where a problem file's cost parameters are, for messages: `section` is "file:line:
/// cost.parameters" (or "file: cost" without the section), `keys` each key's "file:line:
/// cost.parameters.<key>".
struct ParameterLocations {
  std::string section;
  std::vector<std::pair<std::string, std::string>> keys;

  /// Where @p key is: its own location, else "<section>.<key>".
  std::string at(const std::string& key) const;
};

/// Checks @p paramsJson (a JSON object) against @p declared and returns it with the defaults of
/// absent parameters filled in. @throws pemo::InputError at the key's location for an unknown
/// key (listing the known ones) or a value of the wrong type, at the section's for a missing
/// required parameter; @p plugin names the cost in the message.
std::string checkCostParameters(const std::string& plugin,
                                const std::vector<CostParameter>& declared,
                                const std::string& paramsJson, const ParameterLocations& where);

/// @p paramsJson with the defaults of the absent parameters of @p declared filled in
/// (CostInstance::create does it for every declaring plugin); unchanged when it is not a JSON
/// object.
std::string withParameterDefaults(const std::vector<CostParameter>& declared,
                                  const std::string& paramsJson);

}  // namespace pemo::tasks
