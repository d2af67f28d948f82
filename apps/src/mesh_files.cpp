#include "mesh_files.hpp"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "pemo/core/atomic_file.hpp"
#include "pemo/core/error.hpp"

namespace pemo::app {
namespace {

namespace fs = std::filesystem;

void appendPathList(std::vector<std::string>& roots, const char* variable) {
  const char* value = std::getenv(variable);
  if (value == nullptr) return;
  std::stringstream s(value);
  std::string entry;
  while (std::getline(s, entry, ':'))
    if (!entry.empty()) roots.push_back(entry);
}

bool isFile(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

std::vector<float> readAsciiStl(const std::string& path, const std::string& text) {
  std::vector<float> out;
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    if (word != "vertex") continue;
    float x = 0, y = 0, z = 0;
    if (!(in >> x >> y >> z)) throw InputError(path + ": ASCII STL vertex without 3 numbers");
    out.insert(out.end(), {x, y, z});
  }
  if (out.empty() || out.size() % 9 != 0)
    throw InputError(path + ": not an STL file (no triangles found)");
  return out;
}

}  // namespace

std::vector<std::string> packageRoots(const std::vector<std::string>& extra) {
  std::vector<std::string> roots = extra;
  appendPathList(roots, "PEMO_PACKAGE_PATH");
  appendPathList(roots, "ROS_PACKAGE_PATH");
  return roots;
}

std::string resolveMeshFile(const std::string& name, const std::string& urdfDir,
                            const std::vector<std::string>& roots) {
  static const std::string kPackage = "package://";
  static const std::string kFile = "file://";
  if (name.rfind(kPackage, 0) == 0) {
    const std::string rest = name.substr(kPackage.size());
    const auto slash = rest.find('/');
    if (slash == std::string::npos || slash == 0) return "";
    const std::string package = rest.substr(0, slash);
    const std::string inside = rest.substr(slash + 1);
    for (const auto& root : roots) {
      const fs::path r(root);
      if (isFile(r / package / inside)) return (r / package / inside).string();
      if (r.filename() == package && isFile(r / inside)) return (r / inside).string();
    }
    return "";
  }
  const fs::path path = name.rfind(kFile, 0) == 0      ? fs::path(name.substr(kFile.size()))
                        : fs::path(name).is_absolute() ? fs::path(name)
                                                       : fs::path(urdfDir) / name;
  return isFile(path) ? path.string() : "";
}

std::vector<float> readStl(const std::string& path) {
  const std::string bytes = readTextFile(path, kMaxMeshBytes);
  // Binary STL: 80-byte header, uint32 count, 50 bytes per triangle. Some binary files start
  // with "solid" too, so the size decides first.
  if (bytes.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    if (84 + 50 * static_cast<std::size_t>(count) == bytes.size()) {
      std::vector<float> out(9 * static_cast<std::size_t>(count));
      for (std::size_t t = 0; t < count; ++t)
        std::memcpy(out.data() + 9 * t, bytes.data() + 84 + 50 * t + 12, 36);  // after the normal
      return out;
    }
  }
  if (bytes.rfind("solid", 0) == 0) return readAsciiStl(path, bytes);
  throw InputError(path + ": not an STL file (neither binary nor ASCII STL)");
}

}  // namespace pemo::app
