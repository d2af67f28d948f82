// `pemo animate OUTDIR`: (re)writes OUTDIR/animation.html from the folder's summary.json, e.g.
// with another package search path than `pemo solve` had.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "animation_page.hpp"
#include "commands.hpp"
#include "mesh_files.hpp"
#include "saved_solution.hpp"

namespace pemo::app {
namespace {

struct AnimateArgs {
  std::string dir;
  std::string out;
  std::vector<std::string> packagePaths;
};

void runAnimate(const AnimateArgs& args, Context& ctx) {
  const SavedSolution saved = loadSavedSolution(args.dir);
  const std::string file =
      args.out.empty() ? (std::filesystem::path(args.dir) / "animation.html").string() : args.out;
  const AnimationInput input{saved.model,
                             saved.trajectory,
                             saved.effort,
                             saved.model.source,
                             saved.summary.value("problem", std::string()) + " (" +
                                 saved.summary.value("solver", std::string()) + ")",
                             packageRoots(args.packagePaths)};
  writeAnimationPage(file, input, ctx.log);
  ctx.log.info("wrote " + file);
  ctx.exitStatus = 0;
}

}  // namespace

void register_animate(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<AnimateArgs>();
  auto* cmd = app.add_subcommand("animate", "Write the 3D animation page of a solved problem");
  cmd->add_option("outdir", args->dir, "Output folder of pemo solve (reads its summary.json)")
      ->required()
      ->type_name("DIR");
  cmd->add_option("--out", args->out, "Page to write (default DIR/animation.html)")
      ->type_name("FILE");
  cmd->add_option("--package-path", args->packagePaths,
                  "Folder searched for package:// meshes, before PEMO_PACKAGE_PATH and "
                  "ROS_PACKAGE_PATH")
      ->type_name("DIR");
  cmd->callback([args, &ctx] { runAnimate(*args, ctx); });
}

}  // namespace pemo::app
