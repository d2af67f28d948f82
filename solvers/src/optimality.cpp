#include "pemo/solvers/optimality.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "nnls/nnls.hpp"

namespace pemo::solvers {

namespace {

// |J_j|_∞ of every row.
Eigen::VectorXd rowNorms(const KktPoint& p) {
  Eigen::VectorXd norms = Eigen::VectorXd::Zero(p.c.size());
  for (std::size_t e = 0; e < p.entries.size(); ++e) {
    const int r = p.entries[e].row;
    norms[r] = std::max(norms[r], std::abs(p.jacobian[static_cast<Eigen::Index>(e)]));
  }
  return norms;
}

// ∇f + Jᵀλ + z.
Eigen::VectorXd stationarityResidual(const KktPoint& p, const Eigen::VectorXd& lambda,
                                     const Eigen::VectorXd& z) {
  Eigen::VectorXd r = p.gradient + z;
  for (std::size_t e = 0; e < p.entries.size(); ++e)
    r[p.entries[e].col] += p.jacobian[static_cast<Eigen::Index>(e)] * lambda[p.entries[e].row];
  return r;
}

// Distance of `value` to the bound a multiplier of sign `multiplier` names (upper when
// positive), or infinity when that bound is infinite; 0 for an equality. A violated bound
// counts as 0: feasibility is the other check's business.
double slackTo(double value, double lower, double upper, double multiplier) {
  if (lower == upper) return 0.0;
  const double bound = multiplier > 0 ? upper : lower;
  if (!std::isfinite(bound)) return std::numeric_limits<double>::infinity();
  return std::max(0.0, multiplier > 0 ? bound - value : value - bound);
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", value);
  return text;
}

std::string condition(const char* name, double value, double tolerance) {
  return std::string(name) + " " + number(value) + (value <= tolerance ? " <= " : " > ") +
         number(tolerance);
}

// How far the worst measure is past its tolerance (<= 1: certified).
double worstRatio(const Optimality& o) {
  return std::max({o.stationarity / o.tolerances.stationarity,
                   o.complementarity / o.tolerances.complementarity, o.sign / o.tolerances.sign});
}

}  // namespace

const char* toString(MultiplierSource source) {
  switch (source) {
    case MultiplierSource::None:
      return "none";
    case MultiplierSource::Backend:
      return "backend";
    case MultiplierSource::LeastSquares:
      return "least_squares";
  }
  return "unknown";
}

std::string Optimality::describe() const {
  if (!notChecked.empty()) return "not checked: " + notChecked;
  if (multipliers == MultiplierSource::None) return "not computed";
  std::string text = condition("stationarity", stationarity, tolerances.stationarity) + ", " +
                     condition("complementarity", complementarity, tolerances.complementarity) +
                     ", " + condition("signs", sign, tolerances.sign) + " (" +
                     (multipliers == MultiplierSource::Backend ? "backend" : "least-squares") +
                     " multipliers on " + std::to_string(activeRows) + " rows, " +
                     std::to_string(activeBounds) + " bounds)";
  return text;
}

std::string Optimality::failure() const {
  if (certified) return {};
  if (!notChecked.empty()) return "optimality not checked: " + notChecked;
  if (multipliers == MultiplierSource::None) return "optimality not computed";
  std::string text;
  if (stationarity > tolerances.stationarity) {
    text = condition("stationarity", stationarity, tolerances.stationarity);
    if (freeSignStationarity >= 0 && freeSignStationarity <= tolerances.stationarity)
      text += " (" + number(freeSignStationarity) +
              " with free signs: a multiplier would need the wrong sign)";
  } else if (complementarity > tolerances.complementarity) {
    text = condition("complementarity", complementarity, tolerances.complementarity);
  } else {
    text = condition("signs", sign, tolerances.sign);
  }
  return text + " (" + (multipliers == MultiplierSource::Backend ? "backend" : "least-squares") +
         " multipliers)";
}

KktPoint evaluateKktPoint(NlpProblem& problem, const Eigen::VectorXd& x) {
  KktPoint p;
  p.x = x;
  p.xLower = problem.variableLower();
  p.xUpper = problem.variableUpper();
  p.cLower = problem.constraintLower();
  p.cUpper = problem.constraintUpper();
  p.entries = problem.jacobianStructure();
  p.c.resize(problem.numConstraints());
  p.gradient.resize(problem.numVariables());
  p.jacobian.resize(static_cast<Eigen::Index>(p.entries.size()));
  problem.evalValues(p.x, p.f, p.c);
  problem.evalDerivatives(p.x, p.gradient, p.jacobian);
  return p;
}

Optimality checkMultipliers(const KktPoint& p, const Eigen::VectorXd& lambda,
                            const Eigen::VectorXd& z, const OptimalityTolerances& tolerances) {
  Optimality o;
  o.multipliers = MultiplierSource::Backend;
  o.tolerances = tolerances;
  o.constraintMultipliers = lambda;
  o.boundMultipliers = z;
  const Eigen::VectorXd norms = rowNorms(p);
  double scale = std::max(1.0, p.gradient.lpNorm<Eigen::Infinity>());
  for (Eigen::Index j = 0; j < lambda.size(); ++j)
    scale = std::max(scale, std::abs(lambda[j]) * norms[j]);
  if (z.size() > 0) scale = std::max(scale, z.lpNorm<Eigen::Infinity>());
  o.scale = scale;
  o.stationarity = stationarityResidual(p, lambda, z).lpNorm<Eigen::Infinity>() / scale;

  const double objectiveScale = std::max(1.0, std::abs(p.f));
  // One multiplier: its complementarity, or its sign when it names an infinite bound.
  auto consider = [&](double multiplier, double term, double value, double lower, double upper,
                      int& count) {
    if (multiplier == 0.0) return;
    ++count;
    const double slack = slackTo(value, lower, upper, multiplier);
    if (std::isinf(slack))
      o.sign = std::max(o.sign, term / scale);
    else
      o.complementarity =
          std::max(o.complementarity, std::abs(multiplier) * slack / objectiveScale);
  };
  for (Eigen::Index j = 0; j < lambda.size(); ++j)
    consider(lambda[j], std::abs(lambda[j]) * norms[j], p.c[j], p.cLower[j], p.cUpper[j],
             o.activeRows);
  for (Eigen::Index i = 0; i < z.size(); ++i)
    consider(z[i], std::abs(z[i]), p.x[i], p.xLower[i], p.xUpper[i], o.activeBounds);
  o.certified = worstRatio(o) <= 1.0;
  return o;
}

Optimality checkLeastSquares(const KktPoint& p, const OptimalityTolerances& tolerances) {
  const Eigen::Index n = p.x.size();
  const Eigen::Index m = p.c.size();
  // Active columns: +J_jᵀ (λ_j >= 0) near an upper bound, -J_jᵀ (λ_j = -y <= 0) near a lower
  // one, free sign near both (an equality); likewise ±e_i for the variable bounds.
  std::vector<int> columnOfRow(static_cast<std::size_t>(m), -1);
  std::vector<double> signs;
  std::vector<int> rows, bounds;  // which row / variable each column is (-1: the other kind)
  auto activeSign = [&](double value, double lower, double upper, double& sign) {
    const bool nearUpper = std::isfinite(upper) && upper - value <= tolerances.active;
    const bool nearLower = std::isfinite(lower) && value - lower <= tolerances.active;
    sign = nearUpper && nearLower ? 0.0 : (nearUpper ? 1.0 : -1.0);
    return nearUpper || nearLower;
  };
  for (Eigen::Index j = 0; j < m; ++j) {
    double sign = 0.0;
    if (!activeSign(p.c[j], p.cLower[j], p.cUpper[j], sign)) continue;
    columnOfRow[static_cast<std::size_t>(j)] = static_cast<int>(signs.size());
    signs.push_back(sign);
    rows.push_back(static_cast<int>(j));
    bounds.push_back(-1);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    double sign = 0.0;
    if (!activeSign(p.x[i], p.xLower[i], p.xUpper[i], sign)) continue;
    signs.push_back(sign);
    rows.push_back(-1);
    bounds.push_back(static_cast<int>(i));
  }
  const int k = static_cast<int>(signs.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, k);
  for (std::size_t e = 0; e < p.entries.size(); ++e) {
    const int column = columnOfRow[static_cast<std::size_t>(p.entries[e].row)];
    if (column >= 0)
      A(p.entries[e].col, column) = p.jacobian[static_cast<Eigen::Index>(e)] *
                                    (signs[static_cast<std::size_t>(column)] < 0 ? -1.0 : 1.0);
  }
  for (int column = 0; column < k; ++column) {
    const int i = bounds[static_cast<std::size_t>(column)];
    if (i >= 0) A(i, column) = signs[static_cast<std::size_t>(column)] < 0 ? -1.0 : 1.0;
  }
  std::vector<char> free(static_cast<std::size_t>(k));
  for (int column = 0; column < k; ++column)
    free[static_cast<std::size_t>(column)] = signs[static_cast<std::size_t>(column)] == 0.0;

  // Multipliers from column coefficients y (signed columns carry y >= 0).
  auto multipliers = [&](const Eigen::VectorXd& y, Eigen::VectorXd& lambda, Eigen::VectorXd& z) {
    lambda = Eigen::VectorXd::Zero(m);
    z = Eigen::VectorXd::Zero(n);
    for (int column = 0; column < k; ++column) {
      const double value = y[column] * (signs[static_cast<std::size_t>(column)] < 0 ? -1.0 : 1.0);
      const int j = rows[static_cast<std::size_t>(column)];
      if (j >= 0)
        lambda[j] = value;
      else
        z[bounds[static_cast<std::size_t>(column)]] = value;
    }
  };
  const Eigen::VectorXd b = -p.gradient;
  Eigen::VectorXd lambda, z;
  multipliers(detail::signConstrainedLeastSquares(A, b, free), lambda, z);
  Optimality o = checkMultipliers(p, lambda, z, tolerances);
  o.multipliers = MultiplierSource::LeastSquares;
  if (o.stationarity > tolerances.stationarity) {
    Eigen::VectorXd freeLambda, freeZ;
    multipliers(detail::signConstrainedLeastSquares(A, b, std::vector<char>(free.size(), 1)),
                freeLambda, freeZ);
    o.freeSignStationarity = checkMultipliers(p, freeLambda, freeZ, tolerances).stationarity;
  }
  return o;
}

Optimality certifyOptimality(const KktPoint& point, const Eigen::VectorXd& lambda,
                             const Eigen::VectorXd& z, const OptimalityTolerances& tolerances) {
  const bool given = lambda.size() == point.c.size() && z.size() == point.x.size() &&
                     (lambda.size() > 0 || z.size() > 0);
  if (!given) return checkLeastSquares(point, tolerances);
  Optimality backend = checkMultipliers(point, lambda, z, tolerances);
  if (backend.certified) return backend;
  Optimality leastSquares = checkLeastSquares(point, tolerances);
  return worstRatio(leastSquares) < worstRatio(backend) ? leastSquares : backend;
}

}  // namespace pemo::solvers
