#include "hessian_weights.hpp"

#include <cmath>

#include "active_columns.hpp"
#include "nnls/regularized_nnls.hpp"
#include "pemo/solvers/optimality.hpp"

namespace pemo::solvers::detail {

namespace {
// μ of the regularized fit, in units of the unit-length columns. Measured with SLSQP on every
// example (docs/benchmarks.md): 1e-2 made panda_pick 28 iterations under every 1-ulp change of
// t_f's guess (the plain fit: 52-66); 1e-1 shrank the weights enough to cost time_optimal 32
// iterations and talos_arm_time_optimal 105, and panda_pick's path still turned on roundoff.
constexpr double kRegularization = 1e-2;
}  // namespace

Eigen::VectorXd hessianWeights(Evaluator& evaluator, const Eigen::VectorXd& x, double active) {
  KktPoint point;
  if (!evaluator.finalPoint(x, point)) return {};
  const auto fit = [&] {
    const ActiveColumns columns = activeColumns(point, active);
    Eigen::VectorXd lambda, z;
    columns.multipliers(
        regularizedSignConstrainedLeastSquares(columns.A, columns.b, columns.free, kRegularization),
        lambda, z);
    return lambda;
  };
  // When the bounds take the whole gradient (a time-optimal run that stopped with t_f at its
  // lower bound and the torque rows violated), the fit is redone on the rows alone: what
  // matters for the curvature is what the rows would have to carry.
  Eigen::VectorXd lambda = fit();
  if (!lambda.isZero(0.0)) return lambda;
  point.xLower.setConstant(-HUGE_VAL);
  point.xUpper.setConstant(HUGE_VAL);
  return fit();
}

}  // namespace pemo::solvers::detail
