#include "pemo/tasks/cost_parameter.hpp"

#include <nlohmann/json.hpp>

#include "pemo/core/error.hpp"

namespace pemo::tasks {
namespace {

using Json = nlohmann::json;

bool hasType(const Json& v, CostParameterType type) {
  const auto all = [&v](bool (Json::*is)() const noexcept) {
    if (!v.is_array()) return false;
    for (const auto& e : v)
      if (!(e.*is)()) return false;
    return true;
  };
  switch (type) {
    case CostParameterType::Number:
      return v.is_number();
    case CostParameterType::Integer:
      return v.is_number_integer();
    case CostParameterType::Boolean:
      return v.is_boolean();
    case CostParameterType::String:
      return v.is_string();
    case CostParameterType::Numbers:
      return all(&Json::is_number);
    case CostParameterType::Strings:
      return all(&Json::is_string);
  }
  return false;
}

struct TypeText {
  CostParameterType type;
  const char* name;      // as `pemo plugins --json` lists it
  const char* expected;  // as a message says what the value should be
};

constexpr TypeText kTypeTexts[] = {
    {CostParameterType::Number, "number", "a number"},
    {CostParameterType::Integer, "integer", "an integer"},
    {CostParameterType::Boolean, "boolean", "true or false"},
    {CostParameterType::String, "string", "a text"},
    {CostParameterType::Numbers, "numbers", "a list of numbers"},
    {CostParameterType::Strings, "strings", "a list of texts"},
};

const TypeText& textOf(CostParameterType type) {
  for (const auto& t : kTypeTexts)
    if (t.type == type) return t;
  return kTypeTexts[0];  // unreachable: declaredParameters() admits the known types only
}

const char* expected(CostParameterType type) {
  return textOf(type).expected;
}

}  // namespace

const char* toString(CostParameterType type) {
  return textOf(type).name;
}

std::vector<CostParameter> declaredParameters(const std::string& label,
                                              const pemo_cost_parameter* table, uint32_t count) {
  std::vector<CostParameter> out;
  for (uint32_t i = 0; i < count; ++i) {
    const auto& p = table[i];
    const auto fail = [&](const std::string& why) {
      throw PluginError(label + ": declared parameter " + std::to_string(i) + " " + why);
    };
    if (!p.name || p.name[0] == '\0') fail("has no name");
    CostParameter c;
    c.name = p.name;
    for (const auto& seen : out)
      if (seen.name == c.name) fail("'" + c.name + "' is declared twice");
    if (p.type < PEMO_COST_PARAM_NUMBER || p.type > PEMO_COST_PARAM_STRINGS)
      fail("'" + c.name + "' has unknown type " + std::to_string(p.type));
    c.type = static_cast<CostParameterType>(p.type);
    if (!p.doc || p.doc[0] == '\0') fail("'" + c.name + "' has no doc line");
    c.doc = p.doc;
    if (p.default_json) {
      const Json value = Json::parse(p.default_json, nullptr, false);
      if (value.is_discarded() || !(value.is_null() || hasType(value, c.type)))
        fail("'" + c.name + "' has a default that is not " + expected(c.type) +
             " in JSON: " + p.default_json);
      c.defaultJson = value.dump();
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::string ParameterLocations::at(const std::string& key) const {
  for (const auto& [name, location] : keys)
    if (name == key) return location;
  return section + "." + key;
}

std::string checkCostParameters(const std::string& plugin,
                                const std::vector<CostParameter>& declared,
                                const std::string& paramsJson, const ParameterLocations& where) {
  Json params = paramsJson.empty() ? Json::object() : Json::parse(paramsJson);
  for (const auto& item : params.items()) {
    const CostParameter* match = nullptr;
    for (const auto& p : declared)
      if (p.name == item.key()) match = &p;
    if (!match) {
      std::string known;
      for (const auto& p : declared) known += (known.empty() ? "" : ", ") + p.name;
      throw InputError(where.at(item.key()) + ": unknown parameter of cost plugin '" + plugin +
                       "' (known: " + (known.empty() ? "none" : known) + ")");
    }
    if (!hasType(item.value(), match->type))
      throw InputError(where.at(item.key()) + ": expected " + expected(match->type) + " (" +
                       match->doc + ")");
  }
  for (const auto& p : declared)
    if (!params.contains(p.name) && !p.defaultJson)
      throw InputError(where.section + ": missing parameter '" + p.name + "' of cost plugin '" +
                       plugin + "' (" + p.doc + ")");
  return withParameterDefaults(declared, params.dump());
}

std::string withParameterDefaults(const std::vector<CostParameter>& declared,
                                  const std::string& paramsJson) {
  // No text, or null, is no parameters (as the SDK reads it); anything else not an object is
  // left for the plugin's own parsing to report.
  Json params = paramsJson.find_first_not_of(" \t\r\n") == std::string::npos
                    ? Json::object()
                    : Json::parse(paramsJson, nullptr, false);
  if (params.is_null()) params = Json::object();
  if (!params.is_object()) return paramsJson;
  for (const auto& p : declared) {
    if (params.contains(p.name) || !p.defaultJson) continue;
    const Json value = Json::parse(*p.defaultJson);
    if (!value.is_null()) params[p.name] = value;
  }
  return params.dump();
}

}  // namespace pemo::tasks
