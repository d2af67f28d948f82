#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>
#include <sstream>
#include <utility>

#include "pemo/core/atomic_file.hpp"
#include "pemo/core/error.hpp"
#include "pemo/core/utf8.hpp"
#include "pemo/multibody/urdf.hpp"
#include "urdf_inertia.hpp"
#include "urdf_parse.hpp"
#include "urdf_prescan.hpp"
#include "urdf_text.hpp"
#include "urdf_topology.hpp"
#include "urdf_transmissions.hpp"

namespace pemo::multibody {
namespace {

using detail::inQuotes;
using detail::isMovable;
using detail::motion;
using detail::number;
using detail::parseWithUrdfdom;
using detail::toIsometry;

JointLimits limitsOf(const urdf::Joint& joint) {
  JointLimits limits;
  if (!joint.limits) return limits;  // only continuous joints may omit <limit>
  if (joint.type != urdf::Joint::CONTINUOUS) {
    limits.lower = joint.limits->lower;
    limits.upper = joint.limits->upper;
  }
  limits.velocity = joint.limits->velocity;
  limits.effort = joint.limits->effort;
  return limits;
}

// What the options make of one movable joint of the file.
struct JointRole {
  bool active = false;
  double lockedAt = 0.0;
  Actuator actuator;
};

class ModelBuilder {
 public:
  ModelBuilder(const urdf::ModelInterface& urdf, const std::string& source,
               const LoadOptions& options, std::map<std::string, detail::TransmissionDrive> drives)
      : urdf_(urdf), source_(source), options_(options), drives_(std::move(drives)) {}

  Model build() {
    collectJoints();
    checkOptions();
    dropUnusableDrives();
    assignRoles();
    Model model;
    model.source = source_;
    model.rootLink = urdf_.getRoot()->name;
    if (options_.gravity) model.gravity = *options_.gravity;
    traverse(model);
    model.links = std::move(links_);
    finishBodies(model);
    if (!model.joints.empty()) detail::checkMassMatrix(model);
    for (const auto& [name, role] : roles_) {
      if (!role.active) model.locked[name] = role.lockedAt;
    }
    if (model.joints.empty()) {
      if (roles_.empty()) throw ModelError(source_ + ": the robot has no movable joint");
      throw InputError(source_ + ": every movable joint is locked; nothing is left to move");
    }
    return model;
  }

 private:
  std::string where(const std::string& kind, const std::string& name) const {
    return source_ + ": " + kind + " " + inQuotes(name);
  }

  void collectJoints() {
    for (const auto& [name, joint] : urdf_.joints_) {
      if (isMovable(*joint)) movable_[name] = joint.get();
    }
  }

  const urdf::Joint& movableOption(const std::string& name, const char* option) const {
    const auto it = movable_.find(name);
    if (it != movable_.end()) return *it->second;
    if (urdf_.joints_.count(name) != 0) {
      throw InputError(where("joint", name) + " is fixed and cannot be given in " + option);
    }
    throw InputError(source_ + ": " + option + " names joint " + inQuotes(name) +
                     ", which the robot does not have");
  }

  void checkOptions() {
    std::set<std::string> seen;
    for (const std::string& name : options_.activeJoints) {
      movableOption(name, "the active joints");
      if (!seen.insert(name).second) {
        throw InputError(where("joint", name) + " is listed twice among the active joints");
      }
      if (options_.locked.count(name) != 0) {
        throw InputError(where("joint", name) + " is both active and locked");
      }
    }
    for (const auto& [name, value] : options_.locked) {
      const urdf::Joint& joint = movableOption(name, "the locked joints");
      const JointLimits limits = limitsOf(joint);
      if (!std::isfinite(value) || value < limits.lower || value > limits.upper) {
        throw InputError(where("joint", name) + ": locked value " + number(value) +
                         " is outside its limits [" + number(limits.lower) + ", " +
                         number(limits.upper) + "]");
      }
    }
    for (const auto& [name, actuator] : options_.actuators) {
      movableOption(name, "the actuator overrides");
      if (!std::isfinite(actuator.gearRatio) || actuator.gearRatio == 0.0 ||
          !std::isfinite(actuator.rotorInertia) || actuator.rotorInertia < 0.0) {
        throw InputError(where("joint", name) + ": actuator override needs a finite non-zero " +
                         "gear ratio and a finite rotor inertia >= 0 (got " +
                         number(actuator.gearRatio) + ", " + number(actuator.rotorInertia) + ")");
      }
    }
    if (options_.gravity && !options_.gravity->allFinite()) {
      throw InputError(source_ + ": gravity must be finite");
    }
  }

  // Transmissions of joints that are absent (arms cut out of a humanoid keep them) or fixed
  // describe no rotor pemo could model; they are reported and left out.
  void dropUnusableDrives() {
    for (auto it = drives_.begin(); it != drives_.end();) {
      const bool absent = urdf_.joints_.count(it->first) == 0;
      if (!absent && movable_.count(it->first) != 0) {
        ++it;
        continue;
      }
      if (options_.log) {
        options_.log->warn(source_ + ": transmission " + inQuotes(it->second.transmission) +
                           " ignored: joint " + inQuotes(it->first) +
                           (absent ? " is not defined" : " is fixed"));
      }
      it = drives_.erase(it);
    }
  }

  void assignRoles() {
    const std::set<std::string> listed(options_.activeJoints.begin(), options_.activeJoints.end());
    for (const auto& [name, joint] : movable_) {
      JointRole role;
      const auto lock = options_.locked.find(name);
      role.active =
          options_.activeJoints.empty() ? lock == options_.locked.end() : listed.count(name) != 0;
      const JointLimits limits = limitsOf(*joint);
      if (limits.lower > limits.upper) {
        throw ModelError(where("joint", name) + ": lower limit " + number(limits.lower) +
                         " exceeds upper limit " + number(limits.upper));
      }
      if (lock != options_.locked.end()) {
        role.lockedAt = lock->second;
      } else {
        role.lockedAt = std::clamp(0.0, limits.lower, limits.upper);
      }
      if (const auto drive = drives_.find(name); drive != drives_.end()) {
        if (drive->second.gearRatio) role.actuator.gearRatio = *drive->second.gearRatio;
        if (drive->second.rotorInertia) role.actuator.rotorInertia = *drive->second.rotorInertia;
      }
      if (const auto o = options_.actuators.find(name); o != options_.actuators.end()) {
        role.actuator = o->second;
      }
      roles_[name] = role;
    }
    checkNoActiveMimic();
    for (const auto& [name, joint] : movable_)
      if (roles_.at(name).active) checkActive(*joint, limitsOf(*joint));
  }

  // Every active mimic joint in one message, with the caller's way of locking them.
  void checkNoActiveMimic() const {
    std::string joints, lockText;
    int count = 0;
    for (const auto& [name, joint] : movable_) {
      if (!joint->mimic || !roles_.at(name).active) continue;
      ++count;
      joints += (joints.empty() ? "" : ", ") + inQuotes(name) + " (mimics " +
                inQuotes(joint->mimic->joint_name) + ")";
      const bool cli = options_.lockSyntax == LockSyntax::CommandLine;
      lockText += (lockText.empty() ? "" : cli ? "," : ", ") + name + (cli ? "=0" : ": 0");
    }
    if (count == 0) return;
    const std::string how =
        options_.lockSyntax == LockSyntax::CommandLine
            ? "--lock " + lockText
            : "the problem file's key model.locked, e.g. model.locked: {" + lockText + "}";
    throw ModelError(source_ + ": " + (count > 1 ? "joints " : "joint ") + joints +
                     "; pemo has no coupled joints, so " + (count > 1 ? "they" : "it") +
                     " must be locked (" + how + ")");
  }

  void checkActive(const urdf::Joint& joint, const JointLimits& limits) const {
    if (!options_.requireLimits) return;
    if (!(limits.effort > 0.0)) {
      throw ModelError(where("joint", joint.name) + ": effort limit " + number(limits.effort) +
                       " must be > 0 for a joint that is optimized");
    }
    if (!(limits.velocity > 0.0)) {
      throw ModelError(where("joint", joint.name) + ": velocity limit " + number(limits.velocity) +
                       " must be > 0 for a joint that is optimized");
    }
  }

  // Link frames are expressed in the frame of the subsystem that carries them ("owner"): the
  // child link of the nearest active ancestor joint, or the root frame (owner -1).
  struct Visit {
    const urdf::Link* link;
    int owner;
    Eigen::Isometry3d ownerFromLink;
  };

  void traverse(Model& model) {
    const Visit root{urdf_.getRoot().get(), -1, Eigen::Isometry3d::Identity()};
    addLinkInertia(*root.link, root.owner, root.ownerFromLink);
    // Joints are entered when popped, children pushed in reverse: depth first, siblings in
    // urdfdom's order, and an explicit stack so a deep chain cannot overflow the call stack.
    std::vector<std::pair<const urdf::Joint*, Visit>> pending;
    auto pushChildren = [&pending](const Visit& visit) {
      const auto& childJoints = visit.link->child_joints;
      for (auto it = childJoints.rbegin(); it != childJoints.rend(); ++it) {
        pending.emplace_back(it->get(), visit);
      }
    };
    pushChildren(root);
    while (!pending.empty()) {
      const auto [joint, from] = pending.back();
      pending.pop_back();
      const Visit visit = enterJoint(model, *joint, from);
      addLinkInertia(*visit.link, visit.owner, visit.ownerFromLink);
      pushChildren(visit);
    }
  }

  Visit enterJoint(Model& model, const urdf::Joint& joint, const Visit& from) {
    const urdf::Link* child = urdf_.getLink(joint.child_link_name).get();
    const Eigen::Isometry3d origin =
        from.ownerFromLink * toIsometry(joint.parent_to_joint_origin_transform);
    if (!isMovable(joint)) return {child, from.owner, origin};

    const Eigen::Vector3d rawAxis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!(rawAxis.norm() > 0.0)) throw ModelError(where("joint", joint.name) + " has a zero axis");
    const Eigen::Vector3d axis = rawAxis.normalized();
    const JointType type =
        joint.type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
    const JointRole& role = roles_.at(joint.name);
    if (!role.active) {
      // A held rotor turns with the parent body: its axial inertia becomes part of that body.
      if (from.owner >= 0 && role.actuator.rotorInertia > 0.0) {
        const Eigen::Vector3d a = origin.linear() * axis;
        rotorInertia_[static_cast<std::size_t>(from.owner)] +=
            role.actuator.rotorInertia * a * a.transpose();
      }
      return {child, from.owner, origin * motion(type, axis, role.lockedAt)};
    }

    Joint j;
    j.name = joint.name;
    j.parentLink = joint.parent_link_name;
    j.childLink = joint.child_link_name;
    j.type = type;
    j.continuous = joint.type == urdf::Joint::CONTINUOUS;
    j.parent = from.owner;
    j.origin = origin;
    j.axis = axis;
    j.actuator = role.actuator;
    j.limits = limitsOf(joint);
    model.joints.push_back(j);
    sums_.emplace_back();
    rotorInertia_.push_back(Eigen::Matrix3d::Zero());
    groupLinks_.emplace_back();
    linkProblem_.emplace_back();
    return {child, static_cast<int>(model.joints.size()) - 1, Eigen::Isometry3d::Identity()};
  }

  void addLinkInertia(const urdf::Link& link, int owner, const Eigen::Isometry3d& ownerFromLink) {
    links_.push_back({link.name, {owner, ownerFromLink}});
    if (owner < 0) return;  // rigidly attached to the root: never moves, never loads a joint
    const auto index = static_cast<std::size_t>(owner);
    groupLinks_[index].push_back(link.name);
    if (!link.inertial) return;
    const urdf::Inertial& in = *link.inertial;
    if (in.mass < 0.0) {
      throw ModelError(where("link", link.name) + ": mass " + number(in.mass) + " is negative");
    }
    Eigen::Matrix3d inertia;
    inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    // Validity is judged on the merged body (rounding in a small attached part can be harmless);
    // a link's own problem is kept only to point at the culprit if the body fails.
    if (linkProblem_[index].empty()) {
      const detail::InertiaCheck check = detail::checkInertia(inertia);
      if (!check.text.empty())
        linkProblem_[index] = "link " + inQuotes(link.name) + ": " + check.text;
    }
    const Eigen::Isometry3d ownerFromInertial = ownerFromLink * toIsometry(in.origin);
    const Eigen::Matrix3d& r = ownerFromInertial.linear();
    sums_[index].add(in.mass, ownerFromInertial.translation(), r * inertia * r.transpose());
  }

  void finishBodies(Model& model) {
    for (std::size_t i = 0; i < model.joints.size(); ++i) {
      Joint& joint = model.joints[i];
      joint.body = sums_[i].body();
      std::string links;
      for (const std::string& l : groupLinks_[i])
        links += (links.empty() ? "" : ", ") + inQuotes(l);
      const std::string who = where("joint", joint.name) + ": moving body of link" +
                              (groupLinks_[i].size() > 1 ? "s " : " ") + links;
      if (!(joint.body.mass > 0.0)) {
        throw ModelError(who + " has no mass; give its links <inertial> with <mass> > 0");
      }
      const detail::InertiaCheck check =
          detail::checkInertia(joint.body.inertia, sums_[i].roundingScale());
      using Verdict = detail::InertiaCheck::Verdict;
      if (check.verdict == Verdict::NotPositive ||
          (check.verdict == Verdict::BreaksTriangle && options_.requirePhysicalInertia)) {
        throw ModelError(who + ": " + check.text +
                         (linkProblem_[i].empty() || groupLinks_[i].size() == 1
                              ? ""
                              : "; first culprit: " + linkProblem_[i]));
      }
      joint.body.inertia += rotorInertia_[i];
    }
  }

  const urdf::ModelInterface& urdf_;
  const std::string& source_;
  const LoadOptions& options_;
  std::map<std::string, detail::TransmissionDrive> drives_;
  std::map<std::string, const urdf::Joint*> movable_;
  std::map<std::string, JointRole> roles_;
  std::vector<detail::RigidBodySum> sums_;            // per model joint
  std::vector<Eigen::Matrix3d> rotorInertia_;         // held rotors carried, per model joint
  std::vector<std::vector<std::string>> groupLinks_;  // links merged into each body
  std::vector<std::string> linkProblem_;              // first invalid link inertia per body
  std::vector<Link> links_;                           // every link visited, in order
};

}  // namespace

Model loadUrdfString(const std::string& xml, const std::string& sourceName,
                     const LoadOptions& options) {
  if (xml.size() > kMaxUrdfBytes) {
    throw InputError(sourceName + ": " + std::to_string(xml.size()) +
                     " bytes is more than the URDF size limit of 16 MiB");
  }
  detail::prescanUrdf(xml, sourceName);
  // TinyXML passes any bytes through into names, which `pemo inspect` then cannot write as JSON.
  if (const std::string problem = utf8Problem(xml); !problem.empty()) {
    throw ModelError(sourceName + ":" + problem + " (pemo reads URDF text as UTF-8)");
  }
  TiXmlDocument document;
  document.Parse(xml.c_str());
  if (document.Error()) {
    const int row = document.ErrorRow();
    throw ModelError(sourceName + ": not valid XML (" +
                     (row > 0 ? "line " + std::to_string(row) + ": " : std::string()) +
                     document.ErrorDesc() + ")");
  }
  const TiXmlElement* robot = document.RootElement();
  if (robot == nullptr || robot->ValueStr() != "robot") {
    throw ModelError(sourceName + ": not a URDF: the top element is <" +
                     (robot ? robot->ValueStr() : std::string()) + ">, expected <robot>");
  }
  detail::checkTopology(*robot, sourceName);
  const auto drives = detail::readTransmissions(*robot, sourceName, options.log);
  const urdf::ModelInterfaceSharedPtr urdf = parseWithUrdfdom(xml, sourceName);
  return ModelBuilder(*urdf, sourceName, options, drives).build();
}

Model loadUrdf(const std::string& path, const LoadOptions& options) {
  return loadUrdfString(readTextFile(path, kMaxUrdfBytes), path, options);
}

}  // namespace pemo::multibody
