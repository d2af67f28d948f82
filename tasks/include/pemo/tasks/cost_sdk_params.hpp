/// @file
/// The cost parameters as a plugin reads them (part of the SDK, cost_sdk.hpp).
#ifndef PEMO_TASKS_COST_SDK_PARAMS_HPP
#define PEMO_TASKS_COST_SDK_PARAMS_HPP

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace pemo::sdk {

/// Thrown (inside the plugin) for a bad parameter or a request the model cannot satisfy;
/// its message reaches the user as the reason create failed.
class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Read-only view of the cost parameters (a JSON object from the problem file).
/// Getters without a fallback make the key required.
class Params {
 public:
  /// @param json JSON object text; an empty text or "null" means no parameters.
  explicit Params(const char* json) {
    const std::string text = json ? json : "";
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
      json_ = nlohmann::json::object();
      return;
    }
    try {
      json_ = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      throw ParamError(std::string("parameters are not valid JSON: ") + e.what());
    }
    if (json_.is_null()) json_ = nlohmann::json::object();
    if (!json_.is_object()) throw ParamError("parameters must be a mapping of names to values");
  }

  bool has(const std::string& key) const { return json_.contains(key); }
  const nlohmann::json& json() const { return json_; }

  double number(const std::string& key) const { return toNumber(key, required(key)); }
  double number(const std::string& key, double fallback) const {
    return has(key) ? toNumber(key, json_.at(key)) : fallback;
  }

  long integer(const std::string& key) const { return toInteger(key, required(key)); }
  long integer(const std::string& key, long fallback) const {
    return has(key) ? toInteger(key, json_.at(key)) : fallback;
  }

  bool boolean(const std::string& key, bool fallback) const {
    if (!has(key)) return fallback;
    const auto& v = json_.at(key);
    if (!v.is_boolean()) throw ParamError("parameter '" + key + "': expected true or false");
    return v.get<bool>();
  }

  std::string string(const std::string& key) const { return toString(key, required(key)); }
  std::string string(const std::string& key, const std::string& fallback) const {
    return has(key) ? toString(key, json_.at(key)) : fallback;
  }

  /// A list of numbers; @p size > 0 demands exactly that many.
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback,
                              std::size_t size = 0) const {
    if (!has(key)) return fallback;
    const auto& v = json_.at(key);
    if (!v.is_array()) throw ParamError("parameter '" + key + "': expected a list of numbers");
    if (size > 0 && v.size() != size)
      throw ParamError("parameter '" + key + "': expected " + std::to_string(size) +
                       " numbers, got " + std::to_string(v.size()));
    std::vector<double> out;
    out.reserve(v.size());
    for (const auto& e : v) out.push_back(toNumber(key, e));
    return out;
  }

  std::vector<std::string> strings(const std::string& key,
                                   const std::vector<std::string>& fallback) const {
    if (!has(key)) return fallback;
    const auto& v = json_.at(key);
    if (!v.is_array()) throw ParamError("parameter '" + key + "': expected a list of strings");
    std::vector<std::string> out;
    for (const auto& e : v) out.push_back(toString(key, e));
    return out;
  }

  /// Throws ParamError naming the first key not in @p known, so typos in a problem file are
  /// reported instead of silently falling back to a default.
  void rejectUnknown(std::initializer_list<const char*> known) const { rejectUnknownIn(known); }
  /// rejectUnknown() for any range of names (const char*).
  template <class Names>
  void rejectUnknownIn(const Names& known) const {
    for (const auto& item : json_.items()) {
      bool found = false;
      for (const char* k : known) found = found || item.key() == k;
      if (found) continue;
      std::string list;
      for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      throw ParamError("unknown parameter '" + item.key() +
                       "' (known: " + (list.empty() ? std::string("none") : list) + ")");
    }
  }

 private:
  const nlohmann::json& required(const std::string& key) const {
    if (!has(key)) throw ParamError("missing parameter '" + key + "'");
    return json_.at(key);
  }
  static double toNumber(const std::string& key, const nlohmann::json& v) {
    if (!v.is_number()) throw ParamError("parameter '" + key + "': expected a number");
    return v.get<double>();
  }
  static long toInteger(const std::string& key, const nlohmann::json& v) {
    if (!v.is_number_integer()) throw ParamError("parameter '" + key + "': expected an integer");
    return v.get<long>();
  }
  static std::string toString(const std::string& key, const nlohmann::json& v) {
    if (!v.is_string()) throw ParamError("parameter '" + key + "': expected a string");
    return v.get<std::string>();
  }

  nlohmann::json json_;
};

}  // namespace pemo::sdk

#endif  // PEMO_TASKS_COST_SDK_PARAMS_HPP
