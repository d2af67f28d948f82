#include "cost_check_report.hpp"

#include <cstdio>

namespace pemo::app {

bool reportCostCheck(tasks::Task& task, const tasks::CostCheckOptions& options, std::ostream& table,
                     Log& log) {
  const auto& cost = *task.cost;
  const auto check = tasks::checkCostDerivatives(task.model, task.spec, *task.cost, options);
  table << "derivatives of " << cost.library().label() << " at " << check.samples
        << " random samples of " << task.spec.file << "\n"
        << tasks::formatCostCheck(check);
  const auto* failure = check.failure();
  if (!failure) return true;
  char numbers[160];
  std::snprintf(numbers, sizeof numbers,
                "worst relative error %.3g at t = %.4g s, entry %d (tolerance %g)", failure->worst,
                failure->t, failure->entry, options.tolerance);
  log.error(cost.library().label() + ": " + failure->quantity +
            " does not match central differences: " + numbers);
  return false;
}

}  // namespace pemo::app
