#pragma once
// The `limits:` section shared by problem files and `pemo verify --limits` files.

#include <string>

#include "pemo/multibody/model.hpp"
#include "pemo/tasks/limits_file.hpp"
#include "yaml_view.hpp"

namespace pemo::tasks::detail {

/// URDF limits of @p model replaced by @p section (may be null); acceleration and jerk limits
/// only from the section (+inf otherwise). With @p check (a problem file) every joint needs
/// finite velocity and effort limits; otherwise infinite limits are left unchecked.
LimitSet readLimitsSection(const multibody::Model& model, const YamlView* section,
                           const std::string& path, bool check);

}  // namespace pemo::tasks::detail
