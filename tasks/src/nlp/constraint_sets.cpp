#include "nlp/constraint_sets.hpp"

namespace pemo::tasks::detail {

std::vector<std::unique_ptr<ConstraintSet>> makeConstraintSets(const ConstraintContext& context) {
  std::vector<std::unique_ptr<ConstraintSet>> sets;
  sets.push_back(makePositionRows(context));
  sets.push_back(makeVelocityRows(context));
  sets.push_back(makeTorqueRows(context));
  sets.push_back(makeVelocityHullRows(context));
  return sets;
}

}  // namespace pemo::tasks::detail
