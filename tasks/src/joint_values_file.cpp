#include "joint_values_file.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "pemo/core/error.hpp"

namespace pemo::tasks::detail {

Eigen::VectorXd jointVector(const YamlView& v, const multibody::Model& model) {
  const int n = model.nq();
  Eigen::VectorXd out(n);
  if (v.isSequence()) {
    if (static_cast<int>(v.size()) != n)
      v.fail("expected " + std::to_string(n) + " values (joints: " +
             [&] {
               std::string s;
               for (const auto& j : model.jointNames()) s += (s.empty() ? "" : ", ") + j;
               return s;
             }() +
             "), got " + std::to_string(v.size()));
    for (int i = 0; i < n; ++i) out[i] = v.at(i).number();
    return out;
  }
  const Eigen::VectorXd given = someJoints(v, model);
  for (int i = 0; i < n; ++i)
    if (std::isnan(given[i])) v.fail("missing joint '" + model.joints[i].name + "'");
  return given;
}

Eigen::VectorXd someJoints(const YamlView& v, const multibody::Model& model) {
  v.expectMap();
  Eigen::VectorXd out = Eigen::VectorXd::Constant(model.nq(), std::nan(""));
  for (const auto& key : v.keys()) {
    int index = -1;
    try {
      index = model.jointIndex(key);
    } catch (const Error&) {
      v[key].fail("unknown joint '" + key + "'");
    }
    out[index] = v[key].number();
    if (std::isnan(out[index])) v[key].fail("must be a number");
  }
  return out;
}

void checkInside(const YamlView& where, const Eigen::VectorXd& q, const LimitSet& limits,
                 const multibody::Model& model) {
  for (int i = 0; i < q.size(); ++i)
    if (q[i] < limits.lower[i] || q[i] > limits.upper[i])
      where.fail("joint '" + model.joints[i].name + "' = " + std::to_string(q[i]) +
                 " is outside its limits [" + std::to_string(limits.lower[i]) + ", " +
                 std::to_string(limits.upper[i]) + "]");
}

}  // namespace pemo::tasks::detail
