#include "figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace pemo::app {
namespace {

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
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

// The data source of every curve: `csv`, every `every`-th row of it when decimated.
std::string source(int every) {
  return every > 1 ? "csv every " + std::to_string(every) + " " : "csv ";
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
                        const std::string& csv, int every) {
  std::ostringstream s;
  s << header(stem, title, "t [s]", ylabel) << "set yrange [-1.15:1.15]\n"
    << limitLine(1.0, "lc rgb 'black'") << limitLine(-1.0, "lc rgb 'black'")
    << "csv = " << gnuplotString(csv) << "\n"
    << "plot ";
  bool first = true;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const double max = limit(static_cast<Eigen::Index>(j));
    if (!std::isfinite(max) || max <= 0.0) continue;
    s << (first ? "" : ", \\\n     ") << source(every) << "using (column('t')):("
      << column(prefix + joints[j]) << " / " << number(max) << ") with lines lw 2 lt " << j + 1
      << " title " << gnuplotString(joints[j]);
    first = false;
  }
  if (first) s << "NaN notitle";  // no finite limit of this kind: an empty frame
  s << "\n";
  return {stem, s.str()};
}

FigureScript wrenchPart(const std::string& stem, const std::string& title,
                        const std::string& ylabel, const std::string& joint,
                        const char* const (&components)[3], const std::string& csv, int every) {
  std::ostringstream s;
  s << header(stem, title, "t [s]", ylabel) << "csv = " << gnuplotString(csv) << "\n"
    << "plot ";
  for (int c = 0; c < 3; ++c) {
    s << (c ? ", \\\n     " : "") << source(every) << "using (column('t')):("
      << column("wrench." + joint + "." + components[c]) << ") with lines lw 2 lt " << c + 1
      << " title " << gnuplotString(components[c]);
  }
  s << "\n";
  return {stem, s.str()};
}

// Points as an inline data block `name` (rows of comma-separated numbers), so the marks need
// no file of their own beside the CSV.
std::string dataBlock(const std::string& name, const std::vector<std::vector<double>>& rows) {
  std::string block = name + " << EOD\n";
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) block += (c ? "," : "") + number(row[c]);
    block += "\n";
  }
  return block + "EOD\n";
}

FigureScript angles(const std::vector<std::string>& joints, const tasks::LimitSet& limits,
                    const std::string& csv, int every, const std::vector<JointMark>& marks) {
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
  std::vector<std::vector<double>> points;
  for (const JointMark& mark : marks) points.push_back({mark.time, mark.value, mark.joint + 1.0});
  if (!points.empty()) s << dataBlock("$vias", points);
  s << "csv = " << gnuplotString(csv) << "\n"
    << "plot ";
  for (std::size_t j = 0; j < joints.size(); ++j) {
    s << (j ? ", \\\n     " : "") << source(every) << "using (column('t')):("
      << column("q." + joints[j]) << ") with lines lw 2 lt " << j + 1 << " title "
      << gnuplotString(joints[j]);
  }
  // Each mark in its joint's colour (the third column is the joint's line type).
  if (!points.empty())
    s << ", \\\n     $vias using 1:2:3 with points pt 7 ps 1.3 lc variable title 'via points'";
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
                                          const std::string& csvPath, int every,
                                          const std::vector<JointMark>& marks) {
  static const char* const kForces[3] = {"fx", "fy", "fz"};
  static const char* const kMoments[3] = {"mx", "my", "mz"};
  return {
      normalized("torque_normalized", "Normalized motor torques", "τ / τ_max [-]", "tau.", joints,
                 limits.effort, csvPath, every),
      normalized("velocity_normalized", "Normalized joint velocities", "q̇ / q̇_max [-]", "qd.",
                 joints, limits.velocity, csvPath, every),
      wrenchPart("wrench_forces", "Coupling forces of joint " + wrenchJoint + " (its frame)",
                 "f [N]", wrenchJoint, kForces, csvPath, every),
      wrenchPart("wrench_moments", "Coupling moments of joint " + wrenchJoint + " (its frame)",
                 "m [N m]", wrenchJoint, kMoments, csvPath, every),
      angles(joints, limits, csvPath, every, marks),
  };
}

std::vector<FigureScript> taskSpaceFigures(const tasks::TaskSpec& spec,
                                           const std::vector<std::string>& joints,
                                           const std::vector<tasks::TaskLink>& links,
                                           const std::string& csvPath, int every) {
  std::vector<FigureScript> figures;
  if (spec.limits.acceleration.array().isFinite().any())
    figures.push_back(normalized("acceleration_normalized", "Normalized joint accelerations",
                                 "q̈ / q̈_max [-]", "qdd.", joints, spec.limits.acceleration, csvPath,
                                 every));
  for (const auto& taskLink : links) {
    const std::string& link = taskLink.name;
    const std::string stem = "link_" + link;
    std::ostringstream s;
    s << header(stem, "Path of link " + link + ", its targets and workspace bounds", "x [m]",
                "y [m]")
      << "set zlabel 'z [m]'\nset view equal xyz\nset xyplane 0\n";
    std::ostringstream extra;
    for (const auto& bound : spec.workspace) {
      if (bound.link != link) continue;
      if (!bound.box && std::abs(bound.normal.z()) > 1e-9) {
        // The plane as z(x, y) over the path's range.
        extra << ", (" << number(bound.offset) << " - " << number(bound.normal.x()) << " * x - "
              << number(bound.normal.y()) << " * y) / " << number(bound.normal.z())
              << " with lines lc rgb 'gray' title 'plane'";
      }
      if (bound.box && bound.lower.allFinite() && bound.upper.allFinite())
        for (int a = 0; a < 3; ++a)
          for (int corner = 0; corner < 4; ++corner) {
            Eigen::Vector3d from = bound.lower, to;
            const int b = (a + 1) % 3, c = (a + 2) % 3;
            if (corner & 1) from[b] = bound.upper[b];
            if (corner & 2) from[c] = bound.upper[c];
            to = from;
            to[a] = bound.upper[a];
            s << "set arrow from " << number(from.x()) << "," << number(from.y()) << ","
              << number(from.z()) << " to " << number(to.x()) << "," << number(to.y()) << ","
              << number(to.z()) << " nohead lc rgb 'gray'\n";
          }
    }
    // The positions the task sets for this very point (a target on another point of the link is
    // not on this path).
    std::vector<std::vector<double>> targets;
    const auto mark = [&](const tasks::PoseTarget& target, const std::string& label) {
      if (target.link != link || target.point != taskLink.point) return;
      const Eigen::Vector3d& p = target.position;
      targets.push_back({p.x(), p.y(), p.z()});
      s << "set label " << gnuplotString(label) << " at " << number(p.x()) << "," << number(p.y())
        << "," << number(p.z()) << " offset character 1,1 front\n";
    };
    if (spec.hasStartPose) mark(spec.startPose, "start");
    if (spec.hasGoalPose) mark(spec.goalPose, "goal");
    for (std::size_t v = 0; v < spec.viaPoints.size(); ++v)
      mark(spec.viaPoints[v].pose, "via " + std::to_string(v + 1));
    if (!targets.empty()) {
      s << dataBlock("$targets", targets);
      extra << ", $targets using 1:2:3 with points pt 7 ps 1.5 lc rgb 'black' title 'targets'";
    }
    s << "set isosamples 8\ncsv = " << gnuplotString(csvPath) << "\n"
      << "splot " << source(every) << "using (" << column("link." + link + ".x") << "):("
      << column("link." + link + ".y") << "):(" << column("link." + link + ".z")
      << ") with lines lw 2 lt 1 title " << gnuplotString(link) << extra.str() << "\n";
    figures.push_back({stem, s.str()});
  }
  return figures;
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

}  // namespace pemo::app
