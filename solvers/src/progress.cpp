#include "pemo/solvers/progress.hpp"

#include <cstdio>

namespace pemo::solvers {

std::string formatIterationLine(const std::string& solverName, const IterationInfo& info) {
  char line[128];
  std::snprintf(line, sizeof line, " it %5d  f %14.6e  viol %8.1e  t %.2f s", info.iteration,
                info.objective, info.maxViolation, info.elapsed);
  return solverName + line;
}

}  // namespace pemo::solvers
