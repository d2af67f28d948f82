#pragma once

/// @file summary_json.hpp
/// summary.json (DESIGN.md): the outcome of a solve and everything needed to re-check it
/// without the problem file.

#include <nlohmann/json.hpp>

#include "pemo/tasks/task.hpp"

namespace pemo::app {

/// JSON that keeps keys in the order written, so files read top-down like the contract.
using Json = nlohmann::ordered_json;

/// A number for JSON; non-finite values (the infinite limits of continuous joints) become null
/// because JSON has no infinity.
Json jsonNumber(double value);

/// The summary of `result` for `task`. Times in s, angles in rad, torques in N m, violations
/// normalized (see tasks::Violation).
Json summaryJson(const tasks::Task& task, const tasks::TaskResult& result);

}  // namespace pemo::app
