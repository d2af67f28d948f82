#pragma once

// A YAML node that knows where it came from, so every error names the file, the line and the
// key path ("problem.yaml:12: trajectory.samples: expected an integer").

#include <initializer_list>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace pemo::tasks {

class YamlView {
 public:
  YamlView(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  bool has(const std::string& key) const;
  YamlView operator[](const std::string& key) const;  ///< throws if missing
  YamlView at(std::size_t index) const;
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }

  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }
  std::size_t size() const { return node_.size(); }
  /// Keys of a mapping, in file order.
  std::vector<std::string> keys() const;

  /// Throws naming the first key of this mapping that is not in `known` (listing them).
  void expectMap(std::initializer_list<const char*> known) const;
  void expectMap() const;

  /// A finite number of magnitude at most kMaxMagnitude; also accepts "pi", "-pi/4",
  /// "3*pi/4" and the like.
  double number() const;
  double positive() const;
  int integer() const;
  bool boolean() const;
  std::string string() const;

  /// "file:line: path", the prefix of fail()'s message.
  std::string where() const;
  /// "file:line: path: what" as a pemo::InputError.
  [[noreturn]] void fail(const std::string& what) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

/// Largest magnitude of a number in a problem file: no joint value, limit, time or tolerance
/// comes near it, and 1e308 would overflow the squares and products of the dynamics.
inline constexpr double kMaxMagnitude = 1e9;

/// The value of a scalar written as a number or a product/quotient of numbers and `pi`.
/// Returns false if the text is neither.
bool parseNumberExpression(const std::string& text, double& value);

/// @p text parsed as YAML; InputError naming `file:line` for text that is not UTF-8 (yaml-cpp
/// passes any bytes through), not YAML, or holds a key twice in one mapping.
YAML::Node loadYaml(const std::string& text, const std::string& file);

/// Throws InputError "file:line: key.path: duplicate key (first at line N)" for the first
/// key that a mapping of `text` (valid YAML) holds twice; yaml-cpp itself keeps the first.
void rejectDuplicateKeys(const std::string& text, const std::string& file);

/// What a yaml-cpp exception says, in words a user can act on.
std::string yamlErrorText(const YAML::Exception& error);

/// Sets `root` at "a.b.c" to the YAML value `value` (creating mappings on the way).
/// Throws InputError naming `file` when the override is malformed.
void applyOverride(YAML::Node& root, const std::string& assignment, const std::string& file);

}  // namespace pemo::tasks
