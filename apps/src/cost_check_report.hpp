#pragma once

/// @file cost_check_report.hpp
/// The derivative check of a task's cost plugin as `pemo plugins check` and `pemo solve`
/// (solver.derivatives: check) report it.

#include <ostream>

#include "pemo/core/log.hpp"
#include "pemo/tasks/cost_check.hpp"
#include "pemo/tasks/task.hpp"

namespace pemo::app {

/// Checks the task's cost, writes the table to `table` and, on a mismatch, an error naming the
/// worst quantity to the log. Returns true when every quantity passes.
bool reportCostCheck(tasks::Task& task, const tasks::CostCheckOptions& options, std::ostream& table,
                     Log& log);

}  // namespace pemo::app
