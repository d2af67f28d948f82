#include "pemo/multibody/model.hpp"

#include <pemo/core/error.hpp>

namespace pemo::multibody {

int Model::jointIndex(const std::string& name) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == name) return static_cast<int>(i);
  }
  throw InputError((source.empty() ? std::string("model") : source) + ": no movable joint '" +
                   name + "'");
}

const BodyFrame& Model::linkFrame(const std::string& name) const {
  for (const Link& link : links) {
    if (link.name == name) return link.frame;
  }
  throw InputError((source.empty() ? std::string("model") : source) + ": no link '" + name + "'");
}

std::vector<std::string> Model::jointNames() const {
  std::vector<std::string> names;
  names.reserve(joints.size());
  for (const Joint& j : joints) names.push_back(j.name);
  return names;
}

}  // namespace pemo::multibody
