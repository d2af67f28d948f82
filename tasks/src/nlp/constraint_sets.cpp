#include "nlp/constraint_sets.hpp"

namespace pemo::tasks::detail {

std::vector<std::unique_ptr<ConstraintSet>> makeConstraintSets(const ConstraintContext& context) {
  std::vector<std::unique_ptr<ConstraintSet>> sets;
  sets.push_back(makePositionRows(context));
  sets.push_back(makeVelocityRows(context));
  sets.push_back(makeTorqueRows(context));
  sets.push_back(makeVelocityHullRows(context));
  sets.push_back(makeAccelerationHullRows(context));
  sets.push_back(makeJerkHullRows(context));
  sets.push_back(makeGoalPoseRows(context));
  sets.push_back(makeGoalRestRows(context));
  sets.push_back(makeWorkspaceRows(context));
  sets.push_back(makeViaPoseRows(context));
  sets.push_back(makeViaJointRows(context));
  sets.push_back(makeFreeViaRows(context));
  sets.push_back(makeViaOrderRows(context));
  return sets;
}

}  // namespace pemo::tasks::detail
