// `pemo plugins`: every cost plugin file on the search path, whether it loads, and which one a
// bare name in a problem file would pick; `pemo plugins check`: a plugin's derivatives
// against central differences at random samples of a problem.

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "cost_check_report.hpp"
#include "pemo/core/exit_status.hpp"
#include "pemo/tasks/cost_plugin.hpp"
#include "solve_session.hpp"

namespace pemo::app {
namespace {

struct PluginsArgs {
  bool json = false;
};

struct CheckArgs {
  std::string plugin;
  std::string problem;
  std::vector<std::string> sets;
  tasks::CostCheckOptions options;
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

// Declared parameters with their defaults as JSON values; null when the plugin declares none.
nlohmann::json parametersJson(const tasks::CostPluginListing& item) {
  if (!item.declaresParameters) return nullptr;
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : item.parameters)
    out.push_back({{"name", p.name},
                   {"type", tasks::toString(p.type)},
                   {"required", !p.defaultJson},
                   {"default", p.defaultJson ? nlohmann::json::parse(*p.defaultJson) : nullptr},
                   {"doc", p.doc}});
  return out;
}

void printJson(const std::vector<tasks::CostPluginListing>& list) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& item : list)
    out.push_back({{"name", item.name},
                   {"version", item.version},
                   {"path", item.path},
                   {"abi", abiStatus(item)},
                   {"abi_version", item.abiVersion},
                   {"ok", item.ok},
                   {"status", item.status},
                   {"shadowed", item.shadowed},
                   {"build_fingerprint", item.fingerprint},
                   {"parameters", parametersJson(item)}});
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

// The problem's parameters belong to its own cost; another plugin is checked with none unless
// --set gives them.
void runCheck(const CheckArgs& args, Context& ctx) {
  std::vector<std::string> overrides = {"cost.plugin=" + args.plugin};
  const auto problemCost = loadProblem(args.problem, {}, ctx).spec.cost.plugin;
  if (problemCost != args.plugin) overrides.push_back("cost.parameters={}");
  overrides.insert(overrides.end(), args.sets.begin(), args.sets.end());
  auto task = loadProblem(args.problem, overrides, ctx);
  const bool passed = reportCostCheck(task, args.options, std::cout, ctx.log);
  ctx.exitStatus = static_cast<int>(passed ? ExitStatus::Solved : ExitStatus::NotSolved);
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
  auto check = std::make_shared<CheckArgs>();
  auto* sub = cmd->add_subcommand(
      "check", "Compare a cost plugin's derivatives with central differences of its values");
  sub->add_option("name", check->plugin, "Cost plugin (name or path)")
      ->required()
      ->type_name("NAME");
  sub->add_option("--problem", check->problem, "Problem file whose model and limits to sample")
      ->required()
      ->type_name("FILE");
  sub->add_option("--samples", check->options.samples, "Random samples (default 20)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--seed", check->options.seed, "Seed of the samples (default 1)");
  sub->add_option("--tolerance", check->options.tolerance,
                  "Worst relative error accepted per quantity (default 1e-4)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--set", check->sets,
                  "Override a key of the problem file, e.g. cost.parameters.joint=elbow")
      ->type_name("KEY=VALUE")
      ->take_all();
  sub->footer(
      "Exit status 0: every quantity within the tolerance; 1: a mismatch (named on "
      "stderr); 2: invalid input.");
  sub->callback([check, &ctx] { runCheck(*check, ctx); });
  cmd->callback([args, sub, &ctx] {
    if (!sub->parsed()) runPlugins(*args, ctx);
  });
}

}  // namespace pemo::app
