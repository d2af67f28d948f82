// renderFigures(): every figure of a folder drawn by one gnuplot process, bounded in time.

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "child_process.hpp"
#include "figures.hpp"
#include "pemo/core/atomic_file.hpp"

namespace pemo::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDrewMarker = "pemo-drew ";

std::string temporaryName(const std::string& stem) {
  return "." + stem + ".svg.tmp." + std::to_string(::getpid());
}

// One command line per figure: gnuplot abandons a line at its first error, so the marker is
// printed only for a figure whose script ran through. `reset` keeps one figure's arrows and
// ranges out of the next.
std::string driver(const std::vector<FigureScript>& figures) {
  std::ostringstream s;
  s << "set print '-'\n";
  for (const auto& figure : figures)
    s << "reset; outfile = " << gnuplotString(temporaryName(figure.stem)) << "; load "
      << gnuplotString(figure.stem + ".gp") << "; unset output; print "
      << gnuplotString(kDrewMarker + figure.stem) << "\n";
  return s.str();
}

std::string firstErrorLine(const std::string& output) {
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    const auto begin = line.find_first_not_of(" \t^");
    if (begin == std::string::npos || line.rfind(kDrewMarker, 0) == 0) continue;
    return line.substr(begin);
  }
  return "";
}

std::string seconds(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

}  // namespace

int figureDecimation(int rows) {
  return std::max(1, (rows + kFigurePoints - 1) / kFigurePoints);
}

FigureRun renderFigures(const std::string& dir, const std::vector<FigureScript>& figures, Log& log,
                        const RenderLimits& limits) {
  FigureRun run;
  if (figures.empty()) return run;
  const char* custom = std::getenv("PEMO_GNUPLOT");
  const std::string gnuplot = (custom && *custom) ? custom : "gnuplot";
  if (limits.writeScripts)
    for (const auto& figure : figures)
      writeFileAtomically((fs::path(dir) / (figure.stem + ".gp")).string(), figure.script);

  // Less than this is not enough to start gnuplot, let alone draw.
  constexpr double kMinimumSeconds = 0.05;
  const bool noTime = !(limits.timeoutSeconds >= kMinimumSeconds);
  const auto outcome =
      noTime ? ChildOutcome{}
             : runChild({gnuplot}, dir, driver(figures), limits.timeoutSeconds, limits.stop);
  std::error_code ignored;
  for (const auto& figure : figures) {
    const fs::path produced = fs::path(dir) / temporaryName(figure.stem);
    const bool marked = outcome.output.find(kDrewMarker + figure.stem + "\n") != std::string::npos;
    std::error_code ec;
    if (marked && fs::file_size(produced, ec) > 0 && !ec) {
      const fs::path svg = fs::path(dir) / (figure.stem + ".svg");
      fs::rename(produced, svg, ec);
      if (!ec) {
        run.made.push_back(svg.string());
        continue;
      }
    }
    fs::remove(produced, ignored);
    run.missing.push_back(figure.stem);
  }
  if (run.missing.empty()) return run;

  if (noTime)
    run.reason = "no time left for figures (max_wall_time)";
  else if (outcome.startErrno == ENOENT)
    run.reason = gnuplot + " not found";
  else if (outcome.startErrno != 0)
    run.reason = "cannot start " + gnuplot + " (" + outcome.startStep + ": " +
                 std::strerror(outcome.startErrno) + ")";
  else if (outcome.stopped)
    run.reason = gnuplot + " stopped by a signal";
  else if (outcome.timedOut)
    run.reason = gnuplot + " did not finish within the " + seconds(limits.timeoutSeconds) +
                 " s left for figures; killed";
  else {
    run.reason = gnuplot + " failed";
    const auto line = firstErrorLine(outcome.output);
    if (!line.empty()) run.reason += " (" + line + ")";
  }
  run.stopped = outcome.stopped;
  std::string names;
  for (const auto& stem : run.missing) names += (names.empty() ? "" : ", ") + stem;
  if (!run.stopped)
    log.warn(run.reason + "; not drawn: " + names + " (their gnuplot scripts are in " +
             (limits.shownDir.empty() ? dir : limits.shownDir) + ")");
  return run;
}

}  // namespace pemo::app
