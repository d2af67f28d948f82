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
  const int perRow = p + 1;
  SampledBasis sampled;
  sampled.taus = taus;
  sampled.degree = p;
  sampled.first.resize(numSamples);
  // Every row holds exactly p + 1 entries, so the compressed arrays are written directly.
  sampled.N.assign(maxOrder + 1, SampledBasis::Matrix(numSamples, basis.numControlPoints()));
  for (auto& matrix : sampled.N) {
    matrix.resizeNonZeros(numSamples * perRow);
    for (int row = 0; row <= numSamples; ++row) matrix.outerIndexPtr()[row] = row * perRow;
  }

  BasisDerivatives ders;
  for (int row = 0; row < numSamples; ++row) {
    const int span = basis.evaluate(taus[row], maxOrder, ders);
    sampled.first[row] = span - p;
    for (int order = 0; order <= maxOrder; ++order) {
      SampledBasis::Matrix& matrix = sampled.N[order];
      for (int r = 0; r < perRow; ++r) {
        matrix.innerIndexPtr()[row * perRow + r] = span - p + r;
        matrix.valuePtr()[row * perRow + r] = ders(order, r);
      }
    }
  }
  return sampled;
}

}  // namespace pemo::spline
