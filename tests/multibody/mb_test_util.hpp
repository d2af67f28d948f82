#pragma once
// Comparison helpers: relative agreement scaled by the reference's largest entry, so a vector
// of both tiny and large entries is judged like a physicist would judge it.

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <string>

namespace pemo::multibody::test {

template <typename A, typename B>
::testing::AssertionResult nearRelative(const Eigen::MatrixBase<A>& actual,
                                        const Eigen::MatrixBase<B>& expected, double rel) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
    return ::testing::AssertionFailure() << "size mismatch";
  }
  const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
  const double err = (actual - expected).cwiseAbs().maxCoeff();
  if (err <= rel * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "max error " << err << " > " << rel << " * " << scale << "\nactual:\n"
         << actual << "\nexpected:\n"
         << expected;
}

}  // namespace pemo::multibody::test
