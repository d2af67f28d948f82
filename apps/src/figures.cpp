#include "figures.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>

#include "pemo/core/atomic_file.hpp"

namespace pemo::app {
namespace {

namespace fs = std::filesystem;

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string shellQuote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// Common preamble: SVG, no enhanced text (joint names have underscores), output overridable.
std::string header(const std::string& stem, const std::string& title, const std::string& xlabel,
                   const std::string& ylabel) {
  std::ostringstream s;
  s << "# Made by pemo; run `gnuplot " << stem << ".gp` in this folder to redraw " << stem
    << ".svg.\n"
    << "set encoding utf8\n"
    << "set terminal svg size 900,520 dynamic noenhanced font 'sans,13'\n"
    << "if (!exists(\"outfile\")) outfile = " << gnuplotString(stem + ".svg") << "\n"
    << "set output outfile\n"
    << "set datafile separator ','\n"
    << "set title " << gnuplotString(title) << "\n"
    << "set xlabel " << gnuplotString(xlabel) << "\n"
    << "set ylabel " << gnuplotString(ylabel) << "\n"
    << "set grid\n"
    << "set key outside right top\n";
  return s.str();
}

std::string column(const std::string& name) {
  return "column(" + gnuplotString(name) + ")";
}

// A horizontal dashed line at y = value across the whole plot; an arrow, not a function, so
// it neither widens the x range nor takes a place in the key.
std::string limitLine(double value, const std::string& style) {
  return "set arrow from graph 0, first " + number(value) + " to graph 1, first " + number(value) +
         " nohead dt 2 " + style + "\n";
}

// τ/τ_max or q̇/q̇_max of every joint with a finite limit, with the ±1 lines.
FigureScript normalized(const std::string& stem, const std::string& title,
                        const std::string& ylabel, const std::string& prefix,
                        const std::vector<std::string>& joints, const Eigen::VectorXd& limit,
                        const std::string& csv) {
  std::ostringstream s;
  s << header(stem, title, "t [s]", ylabel) << "set yrange [-1.15:1.15]\n"
    << limitLine(1.0, "lc rgb 'black'") << limitLine(-1.0, "lc rgb 'black'")
    << "csv = " << gnuplotString(csv) << "\n"
    << "plot ";
  bool first = true;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const double max = limit(static_cast<Eigen::Index>(j));
    if (!std::isfinite(max) || max <= 0.0) continue;
    s << (first ? "" : ", \\\n     ") << "csv using (column('t')):(" << column(prefix + joints[j])
      << " / " << number(max) << ") with lines lw 2 lt " << j + 1 << " title "
      << gnuplotString(joints[j]);
    first = false;
  }
  if (first) s << "NaN notitle";  // no finite limit of this kind: an empty frame
  s << "\n";
  return {stem, s.str()};
}

FigureScript wrenchPart(const std::string& stem, const std::string& title,
                        const std::string& ylabel, const std::string& joint,
                        const char* const (&components)[3], const std::string& csv) {
  std::ostringstream s;
  s << header(stem, title, "t [s]", ylabel) << "csv = " << gnuplotString(csv) << "\n"
    << "plot ";
  for (int c = 0; c < 3; ++c) {
    s << (c ? ", \\\n     " : "") << "csv using (column('t')):("
      << column("wrench." + joint + "." + components[c]) << ") with lines lw 2 lt " << c + 1
      << " title " << gnuplotString(components[c]);
  }
  s << "\n";
  return {stem, s.str()};
}

FigureScript angles(const std::vector<std::string>& joints, const tasks::LimitSet& limits,
                    const std::string& csv) {
  const std::string stem = "joint_angles";
  std::ostringstream s;
  s << header(stem, "Joint angles and their limits (dashed)", "t [s]", "q [rad]");
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    for (const double bound : {limits.lower(i), limits.upper(i)})
      if (std::isfinite(bound)) s << limitLine(bound, "lt " + std::to_string(j + 1));
  }
  // Autoscaling ignores the limit lines; widen the range so every finite limit shows.
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (Eigen::Index i = 0; i < limits.lower.size(); ++i) {
    if (std::isfinite(limits.lower(i))) low = std::min(low, limits.lower(i));
    if (std::isfinite(limits.upper(i))) high = std::max(high, limits.upper(i));
  }
  if (std::isfinite(low) && std::isfinite(high) && high > low) {
    const double pad = 0.05 * (high - low);
    s << "set yrange [" << number(low - pad) << ":" << number(high + pad) << "]\n";
  }
  s << "csv = " << gnuplotString(csv) << "\n"
    << "plot ";
  for (std::size_t j = 0; j < joints.size(); ++j) {
    s << (j ? ", \\\n     " : "") << "csv using (column('t')):(" << column("q." + joints[j])
      << ") with lines lw 2 lt " << j + 1 << " title " << gnuplotString(joints[j]);
  }
  s << "\n";
  return {stem, s.str()};
}

}  // namespace

std::string gnuplotString(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += (c == '\'') ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

std::vector<FigureScript> solutionFigures(const std::vector<std::string>& joints,
                                          const tasks::LimitSet& limits,
                                          const std::string& wrenchJoint,
                                          const std::string& csvPath) {
  static const char* const kForces[3] = {"fx", "fy", "fz"};
  static const char* const kMoments[3] = {"mx", "my", "mz"};
  return {
      normalized("torque_normalized", "Normalized motor torques", "τ / τ_max [-]", "tau.", joints,
                 limits.effort, csvPath),
      normalized("velocity_normalized", "Normalized joint velocities", "q̇ / q̇_max [-]", "qd.",
                 joints, limits.velocity, csvPath),
      wrenchPart("wrench_forces", "Coupling forces of joint " + wrenchJoint + " (its frame)",
                 "f [N]", wrenchJoint, kForces, csvPath),
      wrenchPart("wrench_moments", "Coupling moments of joint " + wrenchJoint + " (its frame)",
                 "m [N m]", wrenchJoint, kMoments, csvPath),
      angles(joints, limits, csvPath),
  };
}

FigureScript performanceProfileFigure(const std::vector<std::string>& solvers,
                                      const std::string& csvPath) {
  const std::string stem = "performance_profile";
  std::ostringstream s;
  s << header(stem, "Performance profile (Dolan-Moré) of the median wall time",
              "τ: within this factor of the fastest backend [-]", "share of problems solved [-]")
    << "set yrange [0:1.05]\nset logscale x 2\nset key inside right bottom\n"
    << "csv = " << gnuplotString(csvPath) << "\n"
    << "plot ";
  for (std::size_t i = 0; i < solvers.size(); ++i)
    s << (i ? ", \\\n     " : "") << "csv using (column('tau')):(" << column(solvers[i])
      << ") with steps lw 2 lt " << i + 1 << " title " << gnuplotString(solvers[i]);
  s << "\n";
  return {stem, s.str()};
}

std::vector<std::string> renderFigures(const std::string& dir,
                                       const std::vector<FigureScript>& figures, Log& log) {
  const char* custom = std::getenv("PEMO_GNUPLOT");
  const std::string gnuplot = (custom && *custom) ? custom : "gnuplot";
  for (const auto& figure : figures)
    writeFileAtomically((fs::path(dir) / (figure.stem + ".gp")).string(), figure.script);
  std::vector<std::string> made;
  for (const auto& figure : figures) {
    const fs::path script = fs::path(dir) / (figure.stem + ".gp");
    // gnuplot writes a temporary name that we rename, so no reader sees half an SVG.
    const std::string temporary = "." + figure.stem + ".svg.tmp";
    const std::string command = "cd " + shellQuote(dir) + " && " + shellQuote(gnuplot) + " -e " +
                                shellQuote("outfile='" + temporary + "'") + " " +
                                shellQuote(figure.stem + ".gp") + " 2>&1";
    std::string output;
    int status = -1;
    if (FILE* pipe = ::popen(command.c_str(), "r")) {
      char buffer[512];
      while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
      status = ::pclose(pipe);
    }
    const fs::path produced = fs::path(dir) / temporary;
    const bool ok = status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0 &&
                    fs::exists(produced) && fs::file_size(produced) > 0;
    if (!ok) {
      std::error_code ignored;
      fs::remove(produced, ignored);
      const bool missing = status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 127;
      std::string reason = missing ? gnuplot + " not found" : gnuplot + " failed";
      const auto firstLine = output.substr(0, output.find('\n'));
      if (!missing && !firstLine.empty()) reason += " (" + firstLine + ")";
      if (missing) {  // the same for every other figure; their scripts are written
        log.warn(reason + "; figures not drawn, their gnuplot scripts are in " + dir);
        break;
      }
      log.warn(reason + "; kept " + script.string() + " to draw " + figure.stem + ".svg by hand");
      continue;
    }
    const fs::path svg = fs::path(dir) / (figure.stem + ".svg");
    fs::rename(produced, svg);
    made.push_back(svg.string());
  }
  return made;
}

}  // namespace pemo::app
