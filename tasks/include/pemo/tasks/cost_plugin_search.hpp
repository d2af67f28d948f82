#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pemo/tasks/cost_parameter.hpp"

namespace pemo::tasks {

/// Where a cost named by a bare name (e.g. `joint_load`, file `pemo_cost_joint_load.so`) is
/// looked for, in this order.
struct PluginSearchPaths {
  std::string problemDir;              ///< folder of the problem file; empty: none
  std::vector<std::string> extraDirs;  ///< `--plugin-path` folders, in order
  bool useEnvironment = true;          ///< PEMO_PLUGIN_PATH (colon-separated)
  /// Build-tree plugin folder; nullopt: the one pemo was built with (PEMO_BUILD_PLUGIN_DIR)
  /// when this libpemo_tasks is the build tree's own, empty: none.
  std::optional<std::string> buildTreeDir;
  /// Installed plugin folders; nullopt: `<exe dir>/../lib/pemo/plugins` and
  /// `<dir of libpemo_tasks>/pemo/plugins`, empty: none.
  std::optional<std::vector<std::string>> installDirs;
};

/// File name of the plugin called @p name: `pemo_cost_<name>.so`.
std::string costPluginFileName(const std::string& name);

/// True if @p nameOrPath names a file (contains '/' or ends in ".so") rather than a plugin.
bool isCostPluginPath(const std::string& nameOrPath);

/// The folders searched for bare names, in order, without duplicates or missing folders.
std::vector<std::string> costPluginSearchDirs(const PluginSearchPaths& paths);

/// The folders of @p dirs that do not exist (or are not folders): costPluginSearchDirs() skips
/// them, and a user who named one on the command line should hear of it.
std::vector<std::string> missingSearchDirs(const std::vector<std::string>& dirs);

/// The file to load for @p nameOrPath: a path is returned as given (relative ones resolved
/// against problemDir when set), existing or not, so loading it reports what is wrong; a bare
/// name is the first `pemo_cost_<name>.so` in costPluginSearchDirs(), or nullopt.
std::optional<std::string> findCostPlugin(const std::string& nameOrPath,
                                          const PluginSearchPaths& paths);

/// One `pemo_cost_*.so` found in a search folder.
struct CostPluginListing {
  std::string name;     ///< from the descriptor, or from the file name if it did not load
  std::string version;  ///< empty if it did not load
  std::string path;
  std::string fingerprint;                ///< build fingerprint; empty if it did not load
  bool ok = false;                        ///< loaded and passed the ABI checks
  std::string status;                     ///< "ok" or why it cannot be used
  bool shadowed = false;                  ///< an earlier folder has a plugin file of the same name
  uint32_t abiVersion = 0;                ///< the ABI it was built for; 0 if it did not load
  bool declaresParameters = false;        ///< ABI 2 plugins may declare their parameters
  std::vector<CostParameter> parameters;  ///< those declared
};

/// Every plugin file in costPluginSearchDirs(), in search order. Each is loaded and checked;
/// a broken one is listed with its error, never thrown.
std::vector<CostPluginListing> listCostPlugins(const PluginSearchPaths& paths);

}  // namespace pemo::tasks
