#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <system_error>

#include "pemo/core/error.hpp"
#include "pemo/tasks/cost_plugin.hpp"

namespace fs = std::filesystem;

namespace pemo::tasks {
namespace {

constexpr const char* kPrefix = "pemo_cost_";
constexpr const char* kSuffix = ".so";

#ifdef PEMO_INSTALL_PLUGIN_SUBDIR
constexpr const char* kInstallSubdir = PEMO_INSTALL_PLUGIN_SUBDIR;
#else
constexpr const char* kInstallSubdir = "lib/pemo/plugins";
#endif

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Folder of the file holding this code: libpemo_tasks.so, or the program in a static build.
fs::path codeDir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&codeDir), &info) == 0 || !info.dli_fname) return {};
  std::error_code ec;
  const fs::path self = fs::absolute(info.dli_fname, ec);
  return ec ? fs::path() : self.parent_path();
}

// Where pemo itself is installed: next to the running program, and next to this library (a
// program linking an installed pemo need not live in pemo's prefix).
std::vector<std::string> defaultInstallDirs() {
  std::vector<std::string> dirs;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back((exe.parent_path() / ".." / kInstallSubdir).lexically_normal().string());
  const fs::path lib = codeDir();
  if (!lib.empty()) dirs.push_back((lib / "pemo" / "plugins").lexically_normal().string());
  return dirs;
}

// The build tree's plugin folder, but only for the pemo that runs from that build tree: an
// installed copy must not pick up whatever a build folder holds now.
std::string defaultBuildTreeDir() {
#ifdef PEMO_BUILD_PLUGIN_DIR
  const fs::path plugins = PEMO_BUILD_PLUGIN_DIR;  // <build>/<libdir>/pemo/plugins
  std::error_code ec;
  if (fs::equivalent(codeDir(), plugins.parent_path().parent_path(), ec) && !ec)
    return plugins.string();
#endif
  return "";
}

std::string nameFromFile(const fs::path& file) {
  std::string stem = file.filename().string();
  stem = stem.substr(std::string(kPrefix).size());
  return stem.substr(0, stem.size() - std::string(kSuffix).size());
}

}  // namespace

std::string costPluginFileName(const std::string& name) {
  return kPrefix + name + kSuffix;
}

bool isCostPluginPath(const std::string& nameOrPath) {
  return nameOrPath.find('/') != std::string::npos || endsWith(nameOrPath, kSuffix);
}

std::vector<std::string> costPluginSearchDirs(const PluginSearchPaths& paths) {
  std::vector<std::string> candidates;
  if (!paths.problemDir.empty()) candidates.push_back(paths.problemDir);
  candidates.insert(candidates.end(), paths.extraDirs.begin(), paths.extraDirs.end());
  if (paths.useEnvironment) {
    if (const char* env = std::getenv("PEMO_PLUGIN_PATH")) {
      const std::string list = env;
      std::size_t begin = 0;
      while (begin <= list.size()) {
        const std::size_t end = std::min(list.find(':', begin), list.size());
        if (end > begin) candidates.push_back(list.substr(begin, end - begin));
        begin = end + 1;
      }
    }
  }
  candidates.push_back(paths.buildTreeDir ? *paths.buildTreeDir : defaultBuildTreeDir());
  const auto install = paths.installDirs ? *paths.installDirs : defaultInstallDirs();
  candidates.insert(candidates.end(), install.begin(), install.end());

  std::vector<std::string> dirs;
  std::set<fs::path> seen;
  for (const auto& dir : candidates) {
    std::error_code ec;
    if (dir.empty() || !fs::is_directory(dir, ec)) continue;
    const fs::path canonical = fs::canonical(dir, ec);
    if (ec || !seen.insert(canonical).second) continue;
    dirs.push_back(dir);
  }
  return dirs;
}

std::vector<std::string> missingSearchDirs(const std::vector<std::string>& dirs) {
  std::vector<std::string> missing;
  for (const auto& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) missing.push_back(dir);
  }
  return missing;
}

std::optional<std::string> findCostPlugin(const std::string& nameOrPath,
                                          const PluginSearchPaths& paths) {
  if (nameOrPath.empty()) return std::nullopt;
  if (isCostPluginPath(nameOrPath)) {
    const fs::path path(nameOrPath);
    if (path.is_relative() && !paths.problemDir.empty())
      return (fs::path(paths.problemDir) / path).string();
    return nameOrPath;
  }
  for (const auto& dir : costPluginSearchDirs(paths)) {
    const fs::path file = fs::path(dir) / costPluginFileName(nameOrPath);
    std::error_code ec;
    if (fs::is_regular_file(file, ec)) return file.string();
  }
  return std::nullopt;
}

std::vector<CostPluginListing> listCostPlugins(const PluginSearchPaths& paths) {
  std::vector<CostPluginListing> listings;
  std::set<std::string> fileNames;
  for (const auto& dir : costPluginSearchDirs(paths)) {
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind(kPrefix, 0) == 0 && endsWith(name, kSuffix) &&
          name.size() > std::string(kPrefix).size() + std::string(kSuffix).size())
        files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      CostPluginListing item;
      item.path = file.string();
      item.name = nameFromFile(file);
      item.shadowed = !fileNames.insert(file.filename().string()).second;
      try {
        const auto library = CostLibrary::load(item.path);
        item.name = library->name();
        item.version = library->version();
        item.abiVersion = library->abiVersion();
        item.declaresParameters = library->declaresParameters();
        item.parameters = library->parameters();
        item.fingerprint = library->buildFingerprint();
        item.ok = true;
        item.status = "ok";
      } catch (const Error& e) {
        // The message starts with the path, which the listing shows in its own column.
        std::string why = e.what();
        if (why.rfind(item.path + ": ", 0) == 0) why = why.substr(item.path.size() + 2);
        item.status = why;
      }
      listings.push_back(std::move(item));
    }
  }
  return listings;
}

}  // namespace pemo::tasks
