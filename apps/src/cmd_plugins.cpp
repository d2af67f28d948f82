// `pemo plugins`: every cost plugin file on the search path, whether it loads, and which one a
// bare name in a problem file would pick.

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "pemo/tasks/cost_plugin.hpp"

namespace pemo::app {
namespace {

struct PluginsArgs {
  bool json = false;
};

// "ok" for the plugin a bare name loads, "shadowed" for a good one hidden by an earlier
// folder, "error" for one that cannot be used (its reason follows on the next line).
std::string abiStatus(const tasks::CostPluginListing& item) {
  if (!item.ok) return "error";
  return item.shadowed ? "shadowed" : "ok";
}

void printTable(const std::vector<tasks::CostPluginListing>& list) {
  std::size_t nameWidth = 4, versionWidth = 7;
  for (const auto& item : list) {
    nameWidth = std::max(nameWidth, item.name.size());
    versionWidth = std::max(versionWidth, item.version.size());
  }
  auto row = [&](const std::string& name, const std::string& version, const std::string& abi,
                 const std::string& path) {
    std::cout << std::left << std::setw(static_cast<int>(nameWidth)) << name << "  "
              << std::setw(static_cast<int>(versionWidth)) << version << "  " << std::setw(8) << abi
              << "  " << path << "\n";
  };
  row("NAME", "VERSION", "ABI", "PATH");
  for (const auto& item : list) {
    row(item.name, item.version.empty() ? "-" : item.version, abiStatus(item), item.path);
    if (!item.ok) std::cout << "    " << item.status << "\n";
  }
}

void printJson(const std::vector<tasks::CostPluginListing>& list) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& item : list)
    out.push_back({{"name", item.name},
                   {"version", item.version},
                   {"path", item.path},
                   {"abi", abiStatus(item)},
                   {"ok", item.ok},
                   {"status", item.status},
                   {"shadowed", item.shadowed},
                   {"build_fingerprint", item.fingerprint}});
  std::cout << out.dump(2) << "\n";
}

void runPlugins(const PluginsArgs& args, Context& ctx) {
  tasks::PluginSearchPaths paths;
  paths.extraDirs = ctx.pluginPaths;
  const auto dirs = tasks::costPluginSearchDirs(paths);
  for (const auto& dir : dirs) ctx.log.detail("searching " + dir);
  const auto list = tasks::listCostPlugins(paths);
  if (args.json)
    printJson(list);
  else if (list.empty())
    ctx.log.info(dirs.empty()
                     ? "no cost plugin folders exist (use --plugin-path or PEMO_PLUGIN_PATH)"
                     : "no cost plugins found");
  else
    printTable(list);
  // Listing is informational: a broken plugin is reported, not a failure of this command.
  ctx.exitStatus = 0;
}

}  // namespace

void register_plugins(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<PluginsArgs>();
  auto* cmd = app.add_subcommand("plugins",
                                 "List the cost plugins found (name, version, ABI status, path)");
  cmd->add_flag("--json", args->json, "Print the list as JSON on stdout");
  cmd->footer(
      "Search order for a bare cost name: the problem file's folder, --plugin-path, "
      "PEMO_PLUGIN_PATH, the build tree, <prefix>/lib/pemo/plugins.");
  cmd->callback([args, &ctx] { runPlugins(*args, ctx); });
}

}  // namespace pemo::app
