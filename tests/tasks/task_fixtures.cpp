#include "task_fixtures.hpp"

namespace pemo::test {

std::string examplePath(const std::string& relative) {
  return std::string(PEMO_EXAMPLES_DIR) + "/" + relative;
}

tasks::Task taskFromFile(const std::string& path, const std::vector<std::string>& overrides) {
  tasks::PluginSearchPaths paths;
  paths.useEnvironment = false;
  return tasks::loadTask(path, overrides, paths);
}

tasks::Task exampleTask(const std::string& relative, const std::vector<std::string>& overrides) {
  return taskFromFile(examplePath(relative), overrides);
}

}  // namespace pemo::test
