#include "yaml_view.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <yaml-cpp/depthguard.h>

#include "pemo/core/error.hpp"
#include "pemo/core/utf8.hpp"

namespace pemo::tasks {
namespace {

std::string join(std::initializer_list<const char*> names) {
  std::string list;
  for (const char* n : names) list += (list.empty() ? "" : ", ") + std::string(n);
  return list;
}

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

bool parseFactor(const std::string& text, double& value) {
  if (text == "pi") {
    value = M_PI;
    return true;
  }
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

}  // namespace

bool parseNumberExpression(const std::string& raw, double& value) {
  std::string text;
  for (const char c : raw)
    if (c != ' ') text += c;
  double sign = 1.0;
  if (!text.empty() && (text[0] == '-' || text[0] == '+')) {
    sign = text[0] == '-' ? -1.0 : 1.0;
    text.erase(0, 1);
  }
  if (text.empty()) return false;
  double result = 1.0;
  char op = '*';
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    // An exponent's sign ("1e-3") is part of the number, not an operator.
    if (i < text.size() && text[i] != '*' && text[i] != '/') continue;
    double factor = 0.0;
    if (!parseFactor(text.substr(start, i - start), factor)) return false;
    result = op == '*' ? result * factor : result / factor;
    if (i < text.size()) op = text[i];
    start = i + 1;
  }
  value = sign * result;
  return true;
}

bool YamlView::has(const std::string& key) const {
  return node_.IsMap() && node_[key];
}

YamlView YamlView::operator[](const std::string& key) const {
  if (!node_.IsMap()) fail("expected a mapping");
  const YAML::Node child = node_[key];
  if (!child) fail("missing key '" + key + "'");
  return YamlView(child, file_, path_.empty() ? key : path_ + "." + key);
}

YamlView YamlView::at(std::size_t index) const {
  return YamlView(node_[index], file_, path_ + "[" + std::to_string(index) + "]");
}

std::vector<std::string> YamlView::keys() const {
  if (!node_.IsMap()) fail("expected a mapping");
  std::vector<std::string> out;
  for (const auto& item : node_) {
    if (!item.first.IsScalar()) YamlView(item.first, file_, path_).fail("expected a text key");
    out.push_back(item.first.Scalar());
  }
  return out;
}

void YamlView::expectMap() const {
  if (!node_.IsMap()) fail("expected a mapping");
}

void YamlView::expectMap(std::initializer_list<const char*> known) const {
  expectMap();
  for (const auto& item : node_) {
    if (!item.first.IsScalar()) YamlView(item.first, file_, path_).fail("expected a text key");
    const std::string key = item.first.Scalar();
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok)
      YamlView(item.first, file_, path_.empty() ? key : path_ + "." + key)
          .fail("unknown key (known: " + join(known) + ")");
  }
}

double YamlView::number() const {
  double value = 0.0;
  if (!node_.IsScalar() || !parseNumberExpression(node_.Scalar(), value))
    fail("expected a number, got '" + (node_.IsScalar() ? node_.Scalar() : std::string("?")) + "'");
  if (!std::isfinite(value)) fail("expected a finite number, got '" + node_.Scalar() + "'");
  if (std::abs(value) > kMaxMagnitude)
    fail("'" + node_.Scalar() + "' is beyond the magnitude cap of " + formatNumber(kMaxMagnitude));
  return value;
}

double YamlView::positive() const {
  const double value = number();
  if (!(value > 0.0)) fail("expected a positive number, got " + node_.Scalar());
  return value;
}

int YamlView::integer() const {
  if (node_.IsScalar()) {
    const std::string& text = node_.Scalar();
    char* end = nullptr;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (!text.empty() && end == text.c_str() + text.size() && value >= -(1L << 30) &&
        value <= (1L << 30))
      return static_cast<int>(value);
  }
  fail("expected an integer");
}

bool YamlView::boolean() const {
  if (node_.IsScalar()) {
    const std::string& t = node_.Scalar();
    if (t == "true" || t == "yes" || t == "on") return true;
    if (t == "false" || t == "no" || t == "off") return false;
  }
  fail("expected true or false");
}

std::string YamlView::string() const {
  if (!node_.IsScalar()) fail("expected a text value");
  return node_.Scalar();
}

std::string yamlErrorText(const YAML::Exception& error) {
  // yaml-cpp's recursion guard says only "bad file".
  if (const auto* deep = dynamic_cast<const YAML::DeepRecursion*>(&error))
    return "nested " + std::to_string(deep->depth()) + " levels deep, more than yaml-cpp parses";
  return error.msg;
}

YAML::Node loadYaml(const std::string& text, const std::string& file) {
  if (const std::string problem = utf8Problem(text); !problem.empty())
    throw InputError(file + ":" + problem);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) +
                     ": not valid YAML: " + yamlErrorText(e));
  }
  // yaml-cpp keeps the first of two equal keys; validation is strict, so both are named.
  rejectDuplicateKeys(text, file);
  return root;
}

std::string YamlView::where() const {
  const auto mark = node_.Mark();
  const std::string line = mark.line >= 0 ? ":" + std::to_string(mark.line + 1) : "";
  return file_ + line + (path_.empty() ? "" : ": " + path_);
}

void YamlView::fail(const std::string& what) const {
  throw InputError(where() + ": " + what);
}

void applyOverride(YAML::Node& root, const std::string& assignment, const std::string& file) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(file + ": override '" + assignment + "': expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError(file + ": override '" + assignment + "': " + yamlErrorText(e));
  }
  std::vector<std::string> keys;
  std::size_t start = 0;
  for (std::size_t dot = path.find('.');; dot = path.find('.', start)) {
    keys.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (keys.back().empty())
      throw InputError(file + ": override '" + assignment + "': empty key in '" + path + "'");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  // Backend option names carry their own dot ("ipopt.mu_strategy"): one key, not two levels.
  if (keys.size() > 3 && keys[0] == "solver" && keys[1] == "options") {
    for (std::size_t i = 3; i < keys.size(); ++i) keys[2] += "." + keys[i];
    keys.resize(3);
  }
  if (!root.IsMap()) root = YAML::Node(YAML::NodeType::Map);
  // yaml-cpp nodes are handles: walking with copies and assigning the leaf edits the tree.
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    YAML::Node next = chain.back()[keys[i]];
    if (!next.IsMap()) {
      if (next.IsDefined() && !next.IsNull())
        throw InputError(file + ": override '" + assignment + "': '" + keys[i] +
                         "' is not a mapping");
      next = YAML::Node(YAML::NodeType::Map);
      chain.back()[keys[i]] = next;
    }
    chain.push_back(next);
  }
  chain.back()[keys.back()] = value;
}

}  // namespace pemo::tasks
