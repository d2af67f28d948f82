// Merging must not change the mass distribution: at the same configuration, the first and
// second moments of everything that moves, taken in the root frame, are the same whether summed
// over the model's merged bodies or over the URDF's links (walked independently with urdfdom).
// Checked on the shared robots and on random trees of every joint type with rotated frames.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "pemo/multibody/urdf.hpp"

namespace {

using pemo::multibody::LoadOptions;
using pemo::multibody::Model;

struct Moments {
  double mass = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();   // sum m c
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // inertia about the root origin

  void add(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& inertiaAboutCom) {
    mass += m;
    first += m * c;
    second +=
        inertiaAboutCom + m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
};

Eigen::Isometry3d pose(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  t.translation() << p.position.x, p.position.y, p.position.z;
  return t;
}

// Every joint at the given value (active ones at `activeValue`, held ones at their lock).
Eigen::Isometry3d motion(const urdf::Joint& j, double q) {
  const Eigen::Vector3d axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z).normalized();
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
    m.linear() = Eigen::AngleAxisd(q, axis).toRotationMatrix();
  } else if (j.type == urdf::Joint::PRISMATIC) {
    m.translation() = q * axis;
  }
  return m;
}

void walkLinks(const urdf::ModelInterface& urdf, const Model& model, const urdf::Link& link,
               const Eigen::Isometry3d& rootFromLink, bool moving,
               const std::map<std::string, double>& q, Moments& out) {
  if (moving && link.inertial) {
    const Eigen::Isometry3d t = rootFromLink * pose(link.inertial->origin);
    const auto& in = *link.inertial;
    Eigen::Matrix3d i;
    i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    out.add(in.mass, t.translation(), t.linear() * i * t.linear().transpose());
  }
  for (const auto& j : link.child_joints) {
    const bool active = q.count(j->name) != 0;
    const double value = active                        ? q.at(j->name)
                         : model.locked.count(j->name) ? model.locked.at(j->name)
                                                       : 0.0;
    walkLinks(urdf, model, *urdf.getLink(j->child_link_name),
              rootFromLink * pose(j->parent_to_joint_origin_transform) * motion(*j, value),
              moving || active, q, out);
  }
}

Moments fromModel(const Model& model, const std::map<std::string, double>& q) {
  Moments out;
  std::vector<Eigen::Isometry3d> frame(model.joints.size());
  for (std::size_t n = 0; n < model.joints.size(); ++n) {
    const auto& j = model.joints[n];
    const Eigen::Isometry3d parent =
        j.parent < 0 ? Eigen::Isometry3d::Identity() : frame[static_cast<std::size_t>(j.parent)];
    Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
    if (j.type == pemo::multibody::JointType::Revolute) {
      m.linear() = Eigen::AngleAxisd(q.at(j.name), j.axis).toRotationMatrix();
    } else {
      m.translation() = q.at(j.name) * j.axis;
    }
    frame[n] = parent * j.origin * m;
    const Eigen::Matrix3d r = frame[n].linear();
    out.add(j.body.mass, frame[n] * j.body.com, r * j.body.inertia * r.transpose());
  }
  return out;
}

void expectSameMoments(const std::string& xml, const Model& model, std::mt19937& rng) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
  ASSERT_TRUE(urdf);
  std::uniform_real_distribution<double> angle(-0.5, 0.5);
  std::map<std::string, double> q;
  for (const auto& j : model.joints) {
    q[j.name] =
        std::isfinite(j.limits.lower) ? 0.5 * (j.limits.lower + j.limits.upper) : angle(rng);
  }
  Moments links;
  walkLinks(*urdf, model, *urdf->getRoot(), Eigen::Isometry3d::Identity(), false, q, links);
  const Moments bodies = fromModel(model, q);
  EXPECT_NEAR(bodies.mass, links.mass, 1e-12 * links.mass);
  EXPECT_TRUE(bodies.first.isApprox(links.first, 1e-10))
      << bodies.first.transpose() << " vs " << links.first.transpose();
  EXPECT_TRUE(bodies.second.isApprox(links.second, 1e-10)) << bodies.second << "\nvs\n"
                                                           << links.second;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(UrdfInvariants, SharedRobotsKeepTheirMassDistribution) {
  std::mt19937 rng(7);
  for (const std::string name :
       {"ur5_robot", "panda", "talos_left_arm", "romeo_small", "double_pendulum"}) {
    SCOPED_TRACE(name);
    LoadOptions options;
    if (name == "panda") options.locked["panda_finger_joint2"] = 0.02;
    if (name == "romeo_small") {
      options.requirePhysicalInertia = false;  // known typos in its right arm
      options.locked["TrunkYaw"] = 0.3;        // the whole upper body becomes one held chain
      options.locked["LKneePitch"] = 0.5;
    }
    const std::string path = std::string(PEMO_ROBOTS_DIR) + "/" + name + ".urdf";
    expectSameMoments(readFile(path), pemo::multibody::loadUrdf(path, options), rng);
  }
}

// Random trees: every joint type, axes off the frame axes, rotated joint and inertial frames,
// random held joints at random values.
std::string randomTree(std::mt19937& rng, int links, LoadOptions& options) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.2, 1.0);
  auto triple = [&](double scale) {
    std::ostringstream s;
    s.precision(17);
    s << scale * u(rng) << " " << scale * u(rng) << " " << scale * u(rng);
    return s.str();
  };
  std::ostringstream x;
  x.precision(17);
  x << "<robot name=\"random\"><link name=\"l0\"/>";
  for (int i = 1; i < links; ++i) {
    // A box's principal moments: always a physical inertia, given rotated by the rpy.
    const double m = pos(rng), a = pos(rng), b = pos(rng), c = pos(rng);
    x << "<link name=\"l" << i << "\"><inertial><origin xyz=\"" << triple(0.3) << "\" rpy=\""
      << triple(3.0) << "\"/><mass value=\"" << m << "\"/><inertia ixx=\""
      << m * (b * b + c * c) / 12 << "\" iyy=\"" << m * (a * a + c * c) / 12 << "\" izz=\""
      << m * (a * a + b * b) / 12 << "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>";
    const int parent = std::uniform_int_distribution<int>(0, i - 1)(rng);
    const char* types[] = {"revolute", "continuous", "prismatic", "fixed"};
    // The root's first child moves, so the tree is never empty of joints.
    const std::string type =
        i == 1 ? "revolute" : types[std::uniform_int_distribution<int>(0, 3)(rng)];
    const std::string name = "j" + std::to_string(i);
    x << "<joint name=\"" << name << "\" type=\"" << type << "\"><parent link=\"l" << parent
      << "\"/><child link=\"l" << i << "\"/><origin xyz=\"" << triple(0.5) << "\" rpy=\""
      << triple(3.0) << "\"/><axis xyz=\"" << triple(1.0) << "\"/>";
    if (type == "revolute" || type == "prismatic") {
      x << "<limit lower=\"-0.8\" upper=\"0.9\" effort=\"10\" velocity=\"2\"/>";
    }
    x << "</joint>";
    if (i > 1 && type != "fixed" && u(rng) > 0.4) options.locked[name] = 0.7 * u(rng);
  }
  x << "</robot>";
  return x.str();
}

TEST(UrdfInvariants, RandomTreesKeepTheirMassDistribution) {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 40; ++trial) {
    LoadOptions options;
    const std::string xml = randomTree(rng, 12, options);
    SCOPED_TRACE(xml);
    expectSameMoments(xml, pemo::multibody::loadUrdfString(xml, "random.urdf", options), rng);
  }
}

}  // namespace
