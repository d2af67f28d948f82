#pragma once

#include <string>
#include <vector>

#include "pemo/tasks/task.hpp"

namespace pemo::test {

/// Path of an example problem file, e.g. "humanoid_arm/joint_load.yaml".
std::string examplePath(const std::string& relative);

/// The example task with `overrides` applied.
tasks::Task exampleTask(const std::string& relative,
                        const std::vector<std::string>& overrides = {});

/// The task of any problem file, plugins from the build tree only.
tasks::Task taskFromFile(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace pemo::test
