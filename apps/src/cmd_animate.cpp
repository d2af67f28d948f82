// `pemo animate OUTDIR`: (re)writes OUTDIR/animation.html from the folder's summary.json, e.g.
// with another package search path than `pemo solve` had.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "animation_page.hpp"
#include "commands.hpp"
#include "mesh_files.hpp"
#include "pemo/core/atomic_file.hpp"
#include "pemo/core/result_stage.hpp"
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
  const std::string page = animationPage(input, ctx.log);
  if (args.out.empty()) {
    // The page is a file of the result: the manifest gets its new size, under the folder's lock.
    replaceResultFile(args.dir, "animation.html", page, [&ctx, &args](bool first) {
      if (first) ctx.log.info("waiting: another pemo is writing " + args.dir);
    });
  } else {
    writeFileAtomically(file, page);
  }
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
