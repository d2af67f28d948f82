#include "problem_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

namespace pemo::solvers::detail {

namespace {

std::string sizeDefect(const char* what, Eigen::Index got, int expected) {
  if (got == expected) return {};
  std::ostringstream out;
  out << what << " has size " << got << ", expected " << expected;
  return out.str();
}

std::string boundsDefect(const char* what, const Eigen::VectorXd& lower,
                         const Eigen::VectorXd& upper) {
  for (Eigen::Index i = 0; i < lower.size(); ++i) {
    // Written so that NaN bounds fail too.
    if (!(lower[i] <= upper[i]) || lower[i] == HUGE_VAL || upper[i] == -HUGE_VAL) {
      std::ostringstream out;
      out << what << " bounds of entry " << i << " are invalid: [" << lower[i] << ", " << upper[i]
          << "]";
      return out.str();
    }
  }
  return {};
}

std::string structureDefect(const char* what, const std::vector<SparseEntry>& entries, int rows,
                            int cols, bool lowerTriangle) {
  std::vector<std::pair<int, int>> sorted;
  sorted.reserve(entries.size());
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const SparseEntry& e = entries[k];
    if (e.row < 0 || e.row >= rows || e.col < 0 || e.col >= cols ||
        (lowerTriangle && e.col > e.row)) {
      std::ostringstream out;
      out << what << " entry " << k << " (" << e.row << ", " << e.col << ") is outside the " << rows
          << " x " << cols << (lowerTriangle ? " lower triangle" : " matrix");
      return out.str();
    }
    sorted.emplace_back(e.row, e.col);
  }
  std::sort(sorted.begin(), sorted.end());
  const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
  if (dup != sorted.end()) {
    std::ostringstream out;
    out << what << " lists entry (" << dup->first << ", " << dup->second << ") twice";
    return out.str();
  }
  return {};
}

}  // namespace

std::string findProblemDefect(const NlpProblem& problem) {
  const int n = problem.numVariables();
  const int m = problem.numConstraints();
  if (n <= 0) return "problem has " + std::to_string(n) + " variables";
  if (m < 0) return "problem has " + std::to_string(m) + " constraints";

  const Eigen::VectorXd xl = problem.variableLower();
  const Eigen::VectorXd xu = problem.variableUpper();
  const Eigen::VectorXd cl = problem.constraintLower();
  const Eigen::VectorXd cu = problem.constraintUpper();
  const Eigen::VectorXd x0 = problem.initialGuess();
  for (const std::string& defect : {sizeDefect("variable lower bound", xl.size(), n),
                                    sizeDefect("variable upper bound", xu.size(), n),
                                    sizeDefect("constraint lower bound", cl.size(), m),
                                    sizeDefect("constraint upper bound", cu.size(), m),
                                    sizeDefect("initial guess", x0.size(), n)}) {
    if (!defect.empty()) return defect;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(x0[i])) return "initial guess entry " + std::to_string(i) + " is not finite";
  }
  std::string defect = boundsDefect("variable", xl, xu);
  if (defect.empty()) defect = boundsDefect("constraint", cl, cu);
  if (defect.empty())
    defect = structureDefect("jacobian structure", problem.jacobianStructure(), m, n, false);
  if (defect.empty() && problem.hasHessian()) {
    defect = structureDefect("hessian structure", problem.hessianStructure(), n, n, true);
  }
  return defect;
}

}  // namespace pemo::solvers::detail
