#include "pemo/spline/sampled_basis.hpp"

#include <string>

#include "pemo/core/error.hpp"

namespace pemo::spline {

SampledBasis sampleBasis(const BSplineBasis& basis, const Eigen::VectorXd& taus, int maxOrder) {
  if (maxOrder < 0 || maxOrder > kMaxDerivativeOrder) {
    throw InputError("spline: sampled derivative order " + std::to_string(maxOrder) +
                     " outside 0.." + std::to_string(kMaxDerivativeOrder));
  }
  const int p = basis.degree();
  const int numSamples = static_cast<int>(taus.size());
  SampledBasis sampled;
  sampled.taus = taus;
  sampled.degree = p;
  sampled.first.resize(numSamples);
  sampled.N.assign(maxOrder + 1, SampledBasis::Matrix(numSamples, basis.numControlPoints()));
  for (auto& matrix : sampled.N) matrix.reserve(Eigen::VectorXi::Constant(numSamples, p + 1));

  BasisDerivatives ders;
  for (int row = 0; row < numSamples; ++row) {
    const int span = basis.evaluate(taus[row], maxOrder, ders);
    sampled.first[row] = span - p;
    for (int order = 0; order <= maxOrder; ++order) {
      for (int r = 0; r <= p; ++r) sampled.N[order].insert(row, span - p + r) = ders(order, r);
    }
  }
  for (auto& matrix : sampled.N) matrix.makeCompressed();
  return sampled;
}

}  // namespace pemo::spline
