#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "commands.hpp"
#include "heap_policy.hpp"
#include "pemo/core/error.hpp"
#include "pemo/core/exit_status.hpp"
#include "pemo/core/version.hpp"
#include "pemo/tasks/cost_plugin_search.hpp"
#include "run_control.hpp"

namespace {

// Every subcommand of the tool; `pemo --help` lists them in this order.
const std::vector<pemo::app::RegisterCommand> kCommands = {
    pemo::app::register_dynamics, pemo::app::register_inspect, pemo::app::register_solve,
    pemo::app::register_paper,    pemo::app::register_bench,   pemo::app::register_plugins,
    pemo::app::register_solvers,  pemo::app::register_animate, pemo::app::register_export,
    pemo::app::register_verify,
};

int usageError(pemo::Log& log, const std::string& message) {
  log.error(message + " (see 'pemo --help')");
  return static_cast<int>(pemo::ExitStatus::InvalidInput);
}

}  // namespace

int main(int argc, char** argv) {
  pemo::app::keepSolverWorkspaceMapped();
  pemo::app::Context ctx;
  CLI::App app{
      "pemo - optimal point-to-point motions of robot arms (Projection Equation, "
      "B-splines, SQP / interior point)",
      "pemo"};
  app.set_version_flag("--version", std::string("pemo ") + PEMO_VERSION_STRING);
  bool quiet = false;
  bool verbose = false;
  app.add_flag("-q,--quiet", quiet, "Print only errors");
  app.add_flag("-v,--verbose", verbose, "Print details of the work");
  app.add_option("--plugin-path", ctx.pluginPaths, "Extra folders searched for cost plugins")
      ->type_name("DIR");
  app.parse_complete_callback([&] {
    ctx.log.setVerbosity(quiet     ? pemo::Verbosity::Quiet
                         : verbose ? pemo::Verbosity::Verbose
                                   : pemo::Verbosity::Normal);
    for (const auto& dir : pemo::tasks::missingSearchDirs(ctx.pluginPaths))
      ctx.log.warn("--plugin-path " + dir + ": no such folder; not searched");
  });
  for (const auto registerCommand : kCommands) registerCommand(app, ctx);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help and --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return usageError(ctx.log, e.what());
  } catch (const pemo::app::InterruptedWrite& e) {
    ctx.log.error(e.what());
    return static_cast<int>(pemo::ExitStatus::NotSolved);
  } catch (const pemo::Error& e) {
    ctx.log.error(e.what());
    return static_cast<int>(pemo::exitStatusFor(e));
  } catch (const std::bad_alloc&) {
    ctx.log.error("out of memory while " + pemo::app::activity() + "; nothing was written");
    return static_cast<int>(pemo::ExitStatus::Internal);
  } catch (const std::exception& e) {
    ctx.log.error(std::string("internal: ") + e.what());
    return static_cast<int>(pemo::ExitStatus::Internal);
  }
  if (app.get_subcommands().empty()) {
    std::cerr << app.help();
    return static_cast<int>(pemo::ExitStatus::InvalidInput);
  }
  return ctx.exitStatus;
}
