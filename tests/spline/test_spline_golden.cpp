// Values and derivatives against scipy.interpolate.BSpline (tests/spline/make_golden.py wrote
// golden_bspline.csv; this test needs no Python).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "pemo/spline/bspline_basis.hpp"

namespace pemo::spline {
namespace {

struct GoldenCase {
  int degree = 0;
  std::vector<double> knots;
  std::vector<double> coefficients;
  struct Value {
    double tau;
    int order;
    double value;
  };
  std::vector<Value> values;
};

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) fields.push_back(field);
  return fields;
}

std::map<int, GoldenCase> readGolden(const std::string& path) {
  std::ifstream in(path);
  std::map<int, GoldenCase> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> f = splitCsv(line);
    GoldenCase& c = cases[std::stoi(f.at(1))];
    if (f[0] == "knots") {
      c.degree = std::stoi(f.at(2));
      for (size_t i = 3; i < f.size(); ++i) c.knots.push_back(std::stod(f[i]));
    } else if (f[0] == "coefficients") {
      for (size_t i = 2; i < f.size(); ++i) c.coefficients.push_back(std::stod(f[i]));
    } else if (f[0] == "value") {
      c.values.push_back({std::stod(f.at(2)), std::stoi(f.at(3)), std::stod(f.at(4))});
    }
  }
  return cases;
}

TEST(SplineGolden, MatchesScipyBSpline) {
  const std::string path = std::string(PEMO_SOURCE_DIR) + "/tests/spline/golden_bspline.csv";
  const std::map<int, GoldenCase> cases = readGolden(path);
  ASSERT_EQ(cases.size(), 6u) << path;
  int compared = 0;
  for (const auto& [id, c] : cases) {
    const BSplineBasis basis(
        c.degree, Eigen::Map<const Eigen::VectorXd>(c.knots.data(),
                                                    static_cast<Eigen::Index>(c.knots.size())));
    ASSERT_EQ(basis.numControlPoints(), static_cast<int>(c.coefficients.size())) << "case " << id;
    ASSERT_FALSE(c.values.empty());
    BasisDerivatives ders;
    for (const GoldenCase::Value& v : c.values) {
      const int span = basis.evaluate(v.tau, v.order, ders);
      double value = 0.0;
      for (int r = 0; r <= c.degree; ++r) {
        value += ders(v.order, r) * c.coefficients[span - c.degree + r];
      }
      EXPECT_NEAR(value, v.value, 1e-11 * (1.0 + std::abs(v.value)))
          << "case " << id << " degree " << c.degree << " tau " << v.tau << " order " << v.order;
      ++compared;
    }
  }
  EXPECT_GT(compared, 500);
}

}  // namespace
}  // namespace pemo::spline
