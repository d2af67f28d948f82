#include "hostile_generators.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <stdexcept>

#include "pemo/core/atomic_file.hpp"

namespace pemo::test {
namespace {

namespace fs = std::filesystem;

constexpr int kHundredThousand = 100000;

// 100k elements nested in each other inside <robot>: TinyXML recursed once per level and
// overflowed the stack before pemo scanned the nesting depth.
std::string deepXml() {
  std::string text = "<?xml version=\"1.0\"?>\n<robot name=\"deep\">\n";
  for (int i = 0; i < kHundredThousand; ++i) text += "<a>";
  for (int i = 0; i < kHundredThousand; ++i) text += "</a>";
  return text + "\n</robot>\n";
}

// 100k links, each on its own line, chained by fixed joints to one moving link with a mass:
// a valid robot (10 MiB, under the size cap) but for pemo's cap on the number of links.
std::string manyLinks() {
  std::string text = "<?xml version=\"1.0\"?>\n<robot name=\"many_links\">\n";
  for (int i = 0; i < kHundredThousand - 1; ++i)
    text += "<link name=\"l" + std::to_string(i) + "\"/>\n";
  text +=
      "<link name=\"tip\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" "
      "izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n";
  for (int i = 1; i < kHundredThousand - 1; ++i)
    text += "<joint name=\"j" + std::to_string(i) + "\" type=\"fixed\"><parent link=\"l" +
            std::to_string(i - 1) + "\"/><child link=\"l" + std::to_string(i) + "\"/></joint>\n";
  text += "<joint name=\"tip\" type=\"continuous\"><parent link=\"l" +
          std::to_string(kHundredThousand - 2) +
          "\"/><child link=\"tip\"/><axis xyz=\"0 0 1\"/></joint>\n";
  return text + "</robot>\n";
}

// 100k nested flow sequences under a valid first key.
std::string deepYaml() {
  return "model: " + std::string(kHundredThousand, '[') + std::string(kHundredThousand, ']') + "\n";
}

void writeSparse(const fs::path& path, std::uintmax_t bytes) {
  { std::ofstream(path.string()); }
  fs::resize_file(path, bytes);  // sparse: no disk is used
}

}  // namespace

std::string generateHostileInput(const std::string& name, const std::string& dir) {
  const fs::path path = fs::path(dir) / name;
  fs::create_directories(dir);
  const std::map<std::string, std::function<void()>> generators = {
      {"deep_nesting_100k.urdf", [&] { writeFileAtomically(path.string(), deepXml()); }},
      {"links_100k.urdf", [&] { writeFileAtomically(path.string(), manyLinks()); }},
      {"deep_nesting_100k.yaml", [&] { writeFileAtomically(path.string(), deepYaml()); }},
      // One byte over the caps of URDF (16 MiB) and problem files (1 MiB).
      {"oversized.urdf", [&] { writeSparse(path, (16u << 20) + 1); }},
      {"oversized.yaml", [&] { writeSparse(path, (1u << 20) + 1); }},
  };
  const auto generator = generators.find(name);
  if (generator == generators.end()) throw std::runtime_error("no generator for " + name);
  generator->second();
  return path.string();
}

}  // namespace pemo::test
