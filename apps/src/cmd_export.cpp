// `pemo export OUTDIR --format joint-trajectory|csv [--rate HZ]`: the solution of a `pemo
// solve` folder resampled at a controller's rate (and at the spline's knots), from the spline
// itself (not the CSV grid).

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "joint_trajectory_yaml.hpp"
#include "pemo/core/atomic_file.hpp"
#include "pemo/core/error.hpp"
#include "saved_solution.hpp"
#include "trajectory_csv.hpp"

namespace pemo::app {
namespace {

struct ExportArgs {
  std::string dir;
  std::string format = "joint-trajectory";
  double rate = 1000.0;
  std::string out;
  bool uniform = false;
};

void runExport(const ExportArgs& args, Context& ctx) {
  const bool yaml = args.format == "joint-trajectory";
  if (!yaml && args.format != "csv")
    throw InputError("--format '" + args.format + "': expected joint-trajectory or csv");
  const SavedSolution saved = loadSavedSolution(args.dir);
  const Eigen::VectorXd regular = controllerTimes(saved.trajectory.finalTime(), args.rate);
  const Eigen::VectorXd times = args.uniform ? regular : withKnots(regular, saved.trajectory);
  const auto samples = tasks::sampleSolutionAt(saved.model, saved.trajectory, times);
  const auto joints = saved.model.jointNames();
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", args.rate);
  const std::string file = !args.out.empty()
                               ? args.out
                               : (std::filesystem::path(args.dir) /
                                  (std::string(yaml ? "joint_trajectory_" : "trajectory_") + rate +
                                   (yaml ? "hz.yaml" : "hz.csv")))
                                     .string();
  const std::string comment = "trajectory_msgs/JointTrajectory from pemo export of " +
                              saved.summary.value("problem", std::string()) + ", " + rate +
                              " Hz, SI units";
  writeFileAtomically(
      file, yaml ? jointTrajectoryYaml(samples, joints, comment) : trajectoryCsv(samples, joints));
  ctx.log.info("wrote " + file + " (" + std::to_string(times.size()) + " points: " + rate + " Hz" +
               (args.uniform ? "" : " and the spline's knots") + ")");
  ctx.exitStatus = 0;
}

}  // namespace

void register_export(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<ExportArgs>();
  auto* cmd = app.add_subcommand(
      "export", "Resample a solution at a controller rate as a ROS JointTrajectory (YAML) or CSV");
  cmd->add_option("outdir", args->dir, "Output folder of pemo solve (reads its summary.json)")
      ->required()
      ->type_name("DIR");
  cmd->add_option("--format", args->format, "joint-trajectory (YAML) or csv")
      ->type_name("FORMAT")
      ->capture_default_str();
  cmd->add_option("--rate", args->rate, "Points per second [Hz]")
      ->type_name("HZ")
      ->capture_default_str();
  cmd->add_option("--out", args->out,
                  "File to write (default DIR/joint_trajectory_<rate>hz.yaml or "
                  "DIR/trajectory_<rate>hz.csv)")
      ->type_name("FILE");
  cmd->add_flag("--uniform", args->uniform,
                "Points at the rate only; by default the spline's knots are points too, so that a "
                "quintic through the points is the spline");
  cmd->callback([args, &ctx] { runExport(*args, ctx); });
}

}  // namespace pemo::app
