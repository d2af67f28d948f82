#include "urdf_topology.hpp"

#include <tinyxml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "pemo/core/error.hpp"
#include "pemo/multibody/urdf.hpp"
#include "urdf_text.hpp"

namespace pemo::multibody::detail {
namespace {

std::string magnitudeCap() {
  char text[32];
  std::snprintf(text, sizeof text, "%g", kMaxUrdfMagnitude);
  return text;
}

// strtod accepts "nan", "inf" and overflows to inf; urdfdom's own parser rejects those with a
// message that lands on its console, so they are caught here to name the element, and so are
// finite values too large for the dynamics (kMaxUrdfMagnitude).
void checkFiniteList(const TiXmlElement* element, const char* attribute, const std::string& owner,
                     const std::string& source) {
  if (element == nullptr) return;
  const char* text = element->Attribute(attribute);
  if (text == nullptr) return;
  std::istringstream words(text);
  std::string word;
  while (words >> word) {
    char* end = nullptr;
    const double value = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0') continue;  // not a number at all: urdfdom reports it
    const std::string tag = "<" + element->ValueStr() + " " + attribute + "=\"" + text + "\">";
    if (!std::isfinite(value))
      throw ModelError(source + ": " + owner + ": " + tag + " is not a finite number");
    if (std::abs(value) > kMaxUrdfMagnitude)
      throw ModelError(source + ": " + owner + ": " + tag + ": " + word +
                       " is beyond the magnitude cap of " + magnitudeCap());
  }
}

void checkFiniteOrigin(const TiXmlElement* parent, const std::string& owner,
                       const std::string& source) {
  if (parent == nullptr) return;
  const TiXmlElement* origin = parent->FirstChildElement("origin");
  checkFiniteList(origin, "xyz", owner, source);
  checkFiniteList(origin, "rpy", owner, source);
}

void checkLinkNumbers(const TiXmlElement& link, const std::string& owner,
                      const std::string& source) {
  const TiXmlElement* inertial = link.FirstChildElement("inertial");
  if (inertial == nullptr) return;
  checkFiniteOrigin(inertial, owner, source);
  checkFiniteList(inertial->FirstChildElement("mass"), "value", owner, source);
  const TiXmlElement* inertia = inertial->FirstChildElement("inertia");
  for (const char* a : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
    checkFiniteList(inertia, a, owner, source);
  }
}

void checkJointNumbers(const TiXmlElement& joint, const std::string& owner,
                       const std::string& source) {
  checkFiniteOrigin(&joint, owner, source);
  checkFiniteList(joint.FirstChildElement("axis"), "xyz", owner, source);
  const TiXmlElement* limit = joint.FirstChildElement("limit");
  for (const char* a : {"lower", "upper", "effort", "velocity"}) {
    checkFiniteList(limit, a, owner, source);
  }
  const TiXmlElement* mimic = joint.FirstChildElement("mimic");
  checkFiniteList(mimic, "multiplier", owner, source);
  checkFiniteList(mimic, "offset", owner, source);
}

std::string linkOf(const TiXmlElement& joint, const char* role, const std::string& owner,
                   const std::set<std::string>& links, const std::string& source) {
  const TiXmlElement* element = joint.FirstChildElement(role);
  const char* name = element ? element->Attribute("link") : nullptr;
  if (name == nullptr || *name == '\0') {
    throw ModelError(source + ": " + owner + " has no <" + role + " link=\"...\">");
  }
  if (links.count(name) == 0) {
    throw ModelError(source + ": " + owner + " names " + role + " link " + inQuotes(name) +
                     ", which is not defined");
  }
  return name;
}

}  // namespace

void checkTopology(const TiXmlElement& robot, const std::string& source) {
  std::set<std::string> links;
  std::vector<std::string> linkOrder;
  for (const TiXmlElement* e = robot.FirstChildElement("link"); e != nullptr;
       e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    if (name == nullptr || *name == '\0') throw ModelError(source + ": a <link> has no name");
    if (!links.insert(name).second) {
      throw ModelError(source + ": link " + inQuotes(name) + " is defined twice");
    }
    linkOrder.push_back(name);
    checkLinkNumbers(*e, "link " + inQuotes(name), source);
  }
  if (links.empty()) throw ModelError(source + ": the <robot> has no <link>");

  std::set<std::string> joints;
  std::map<std::string, std::string> parentJointOf;  // child link -> the joint that owns it
  std::multimap<std::string, std::string> childrenOf;
  for (const TiXmlElement* e = robot.FirstChildElement("joint"); e != nullptr;
       e = e->NextSiblingElement("joint")) {
    const char* nameText = e->Attribute("name");
    if (nameText == nullptr || *nameText == '\0') {
      throw ModelError(source + ": a <joint> has no name");
    }
    const std::string name = nameText;
    const std::string owner = "joint " + inQuotes(name);
    if (!joints.insert(name).second) throw ModelError(source + ": " + owner + " is defined twice");
    const char* typeText = e->Attribute("type");
    const std::string type = typeText ? typeText : "";
    if (type == "floating" || type == "planar") {
      throw ModelError(source + ": " + owner + " is " + type +
                       "; pemo supports revolute, continuous, prismatic and fixed joints");
    }
    if (type != "revolute" && type != "continuous" && type != "prismatic" && type != "fixed") {
      throw ModelError(source + ": " + owner + " has unknown type " + inQuotes(type));
    }
    checkJointNumbers(*e, owner, source);
    const std::string parent = linkOf(*e, "parent", owner, links, source);
    const std::string child = linkOf(*e, "child", owner, links, source);
    if (parent == child) {
      throw ModelError(source + ": " + owner + " connects link " + inQuotes(parent) + " to itself");
    }
    const auto [it, inserted] = parentJointOf.emplace(child, name);
    if (!inserted) {
      throw ModelError(source + ": link " + inQuotes(child) + " has two parents (joints " +
                       inQuotes(it->second) + " and " + inQuotes(name) + ")");
    }
    childrenOf.emplace(parent, child);
  }

  std::vector<std::string> roots;
  for (const std::string& link : linkOrder) {
    if (parentJointOf.count(link) == 0) roots.push_back(link);
  }
  if (roots.empty()) {
    throw ModelError(source +
                     ": no root link: every link has a parent, so the joints form a cycle");
  }
  if (roots.size() > 1) {
    throw ModelError(source + ": links " + inQuotes(roots[0]) + " and " + inQuotes(roots[1]) +
                     " both have no parent; a URDF must be one tree with a single root");
  }
  // With one root and at most one parent per link, any link not reachable from the root has
  // an ancestor chain that never ends, i.e. it sits on a cycle.
  std::set<std::string> reached{roots.front()};
  std::vector<std::string> stack{roots.front()};
  while (!stack.empty()) {
    const std::string link = stack.back();
    stack.pop_back();
    const auto range = childrenOf.equal_range(link);
    for (auto it = range.first; it != range.second; ++it) {
      if (reached.insert(it->second).second) stack.push_back(it->second);
    }
  }
  for (const std::string& link : linkOrder) {
    if (reached.count(link) == 0) {
      throw ModelError(source + ": link " + inQuotes(link) + " (child of joint " +
                       inQuotes(parentJointOf.at(link)) + ") lies on a cycle of joints");
    }
  }
}

}  // namespace pemo::multibody::detail
