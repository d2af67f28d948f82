#include "pemo/spline/hodograph.hpp"

#include <string>
#include <utility>

#include "pemo/core/error.hpp"

namespace pemo::spline {
namespace {

// One differentiation (The NURBS Book eq. 3.4): c_i = p / (u_{i+p+1} − u_{i+1}) (d_{i+1} − d_i)
// on the knots without their first and last entry.
Hodograph differentiate(const BSplineBasis& basis) {
  const int p = basis.degree();
  const int n = basis.numControlPoints();
  const Eigen::VectorXd& u = basis.knots();
  Hodograph result;
  result.order = 1;
  result.basis = BSplineBasis(p - 1, Eigen::VectorXd(u.segment(1, u.size() - 2)));
  result.map.resize(n - 1, n);
  result.map.reserve(Eigen::VectorXi::Constant(n - 1, 2));
  for (int i = 0; i < n - 1; ++i) {
    const double weight = p / (u[i + p + 1] - u[i + 1]);
    result.map.insert(i, i) = -weight;
    result.map.insert(i, i + 1) = weight;
  }
  result.map.makeCompressed();
  return result;
}

}  // namespace

Hodograph derivativeControlPoints(const BSplineBasis& basis, int order) {
  if (order < 1 || order > kMaxDerivativeOrder) {
    throw InputError("spline: hodograph order " + std::to_string(order) + " is not 1 to " +
                     std::to_string(kMaxDerivativeOrder));
  }
  if (order > basis.degree()) {
    throw InputError("spline: a degree " + std::to_string(basis.degree()) +
                     " spline has no hodograph of order " + std::to_string(order));
  }
  // A knot repeated p − order + 2 times makes derivative order − 1 jump, so derivative
  // `order` is a Dirac there and the differentiation weights divide by zero.
  if (basis.maxInteriorMultiplicity() > basis.degree() - order + 1) {
    throw InputError("spline: an interior knot repeats " +
                     std::to_string(basis.maxInteriorMultiplicity()) +
                     " times, too often for a derivative of order " + std::to_string(order) +
                     " of degree " + std::to_string(basis.degree()));
  }
  Hodograph result = differentiate(basis);
  for (int r = 2; r <= order; ++r) {
    Hodograph next = differentiate(result.basis);
    next.order = r;
    next.map = next.map * result.map;
    next.map.makeCompressed();
    result = std::move(next);
  }
  return result;
}

}  // namespace pemo::spline
