#include "urdf_parse.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <mutex>

#include "pemo/core/error.hpp"

namespace pemo::multibody::detail {
namespace {

// urdfdom reports why it failed only through console_bridge; this handler keeps the first
// error so the exception can carry it instead of a bare "parse failed" on stderr.
class FirstErrorHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first.empty()) first = text;
  }
  std::string first;
};

}  // namespace

urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& xml, const std::string& source) {
  static std::mutex consoleMutex;  // console_bridge's handler is process-global
  const std::lock_guard<std::mutex> lock(consoleMutex);
  FirstErrorHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  std::string thrown;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    thrown = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  if (model) return model;
  const std::string why = !handler.first.empty() ? handler.first
                          : !thrown.empty()      ? thrown
                                                 : std::string("no reason given");
  throw ModelError(source + ": urdfdom rejected the file: " + why);
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  t.translation() << pose.position.x, pose.position.y, pose.position.z;
  return t;
}

bool isMovable(const urdf::Joint& joint) {
  return joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS ||
         joint.type == urdf::Joint::PRISMATIC;
}

Eigen::Isometry3d motion(JointType type, const Eigen::Vector3d& axis, double q) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (type == JointType::Revolute) {
    m.linear() = Eigen::AngleAxisd(q, axis).toRotationMatrix();
  } else {
    m.translation() = q * axis;
  }
  return m;
}

}  // namespace pemo::multibody::detail
