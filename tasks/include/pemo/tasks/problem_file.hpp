#pragma once

/// @file problem_file.hpp
/// Problem files (YAML), documented key by key in docs/problem-file.md.

#include <string>
#include <vector>

#include "pemo/multibody/model.hpp"
#include "pemo/tasks/task_spec.hpp"

namespace pemo::tasks {

/// A problem file parsed and checked against its model.
struct ParsedProblem {
  TaskSpec spec;
  multibody::Model model;
};

/// Parses `path` strictly: unknown keys, wrong types or sizes, unknown joint names, a start or
/// goal outside the limits, and limits that leave nothing feasible are errors that name the
/// file, the line and the key path. Loads the URDF the file names (relative to its folder).
/// Each override "key.path=value" replaces (or adds) that key first; its value is read as YAML.
/// @throws pemo::InputError, pemo::ModelError
ParsedProblem parseProblemFile(const std::string& path,
                               const std::vector<std::string>& overrides = {});

/// Same for problem text in memory; `path` names it in messages and anchors relative paths.
ParsedProblem parseProblemText(const std::string& text, const std::string& path,
                               const std::vector<std::string>& overrides = {});

}  // namespace pemo::tasks
