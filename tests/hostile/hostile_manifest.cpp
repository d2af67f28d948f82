#include "hostile_manifest.hpp"

#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace pemo::test {
namespace {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(' ');
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(' ') - first + 1);
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (std::size_t bar = line.find(" | "); bar != std::string::npos;
       bar = line.find(" | ", start)) {
    fields.push_back(trim(line.substr(start, bar - start)));
    start = bar + 3;
  }
  fields.push_back(trim(line.substr(start)));
  return fields;
}

}  // namespace

std::vector<HostileCase> readHostileManifest(const std::string& manifest) {
  std::ifstream in(manifest);
  if (!in) throw std::runtime_error(manifest + ": cannot read");
  std::vector<HostileCase> cases;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const auto fields = splitFields(line);
    const std::string where = manifest + ":" + std::to_string(number) + ": ";
    if (fields.size() != 3 || fields[0].empty() || fields[1].empty() || fields[2].empty())
      throw std::runtime_error(where + "expected FILE | COMMAND | EXPECTED");
    HostileCase c;
    c.generated = fields[0][0] == '@';
    c.file = c.generated ? fields[0].substr(1) : fields[0];
    std::istringstream words(fields[1]);
    for (std::string word; words >> word;) c.args.push_back(word);
    c.expected = fields[2];
    c.name = (c.generated ? "generated_" : "") + c.file;
    for (char& ch : c.name)
      if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    for (const auto& other : cases)
      if (other.name == c.name) throw std::runtime_error(where + "case " + c.name + " twice");
    cases.push_back(c);
  }
  return cases;
}

}  // namespace pemo::test
