#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "pemo/core/log.hpp"

namespace pemo::app {

/// What every subcommand shares: the user's verbosity, global search paths, and the exit status
/// the chosen subcommand decided on.
struct Context {
  Log log;
  std::vector<std::string> pluginPaths;  ///< from --plugin-path, searched before PEMO_PLUGIN_PATH
  int exitStatus = 0;
};

/// A subcommand adds itself to `app` and, when chosen, runs from its CLI11 callback and stores
/// its exit status in `ctx`. Errors are thrown as pemo::Error; main() turns them into a status.
using RegisterCommand = void (*)(CLI::App& app, Context& ctx);

// One declaration per subcommand, each defined in cmd_<name>.cpp.
void register_dynamics(CLI::App& app, Context& ctx);  ///< pemo dynamics URDF --q ... --qd ...
void register_inspect(CLI::App& app, Context& ctx);   ///< pemo inspect URDF
void register_solve(CLI::App& app, Context& ctx);     ///< pemo solve PROBLEM.yaml
void register_paper(CLI::App& app, Context& ctx);     ///< pemo paper [--out DIR]
void register_bench(CLI::App& app, Context& ctx);     ///< pemo bench PROBLEM.yaml...
void register_plugins(CLI::App& app, Context& ctx);   ///< pemo plugins [--json]
void register_solvers(CLI::App& app, Context& ctx);   ///< pemo solvers
void register_animate(CLI::App& app, Context& ctx);   ///< pemo animate OUTDIR
void register_export(CLI::App& app, Context& ctx);    ///< pemo export OUTDIR --format ...
void register_verify(CLI::App& app, Context& ctx);    ///< pemo verify URDF TRAJECTORY
}  // namespace pemo::app
