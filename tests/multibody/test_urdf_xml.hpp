#pragma once
// Builders of small URDF texts for the loader tests, so each test shows only what it varies.

#include <string>

namespace pemo::test {

inline const char* kUnitInertia = R"(ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0")";

/// A link with one <inertial>; mass < 0 in @p massText is written as given.
inline std::string urdfLink(const std::string& name, const std::string& massText = "1",
                            const std::string& inertia = kUnitInertia,
                            const std::string& origin = R"(xyz="0 0 0" rpy="0 0 0")") {
  return "<link name=\"" + name + "\"><inertial><origin " + origin + "/><mass value=\"" + massText +
         "\"/><inertia " + inertia + "/></inertial></link>\n";
}

/// A link without <inertial> (a frame only).
inline std::string urdfFrame(const std::string& name) {
  return "<link name=\"" + name + "\"/>\n";
}

inline const char* kLimit = R"(<limit lower="-1" upper="1" effort="10" velocity="2"/>)";

/// A joint; @p body goes inside the element (origin, axis, limit, mimic ...). Revolute and
/// prismatic joints get kLimit unless @p body already has a <limit>.
inline std::string urdfJoint(const std::string& name, const std::string& type,
                             const std::string& parent, const std::string& child,
                             std::string body = "") {
  if ((type == "revolute" || type == "prismatic") && body.find("<limit") == std::string::npos) {
    body += kLimit;
  }
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/>" + body + "</joint>\n";
}

inline std::string urdfRobot(const std::string& content) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"test\">\n" + content + "</robot>\n";
}

/// base -j1-> l1 -j2-> l2, both revolute about z: the smallest valid arm.
inline std::string twoLinkArm(const std::string& extra = "") {
  return urdfRobot(
      urdfFrame("base") + urdfLink("l1") + urdfLink("l2") +
      urdfJoint("j1", "revolute", "base", "l1", R"(<axis xyz="0 0 1"/>)") +
      urdfJoint("j2", "revolute", "l1", "l2", R"(<origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>)") +
      extra);
}

}  // namespace pemo::test
