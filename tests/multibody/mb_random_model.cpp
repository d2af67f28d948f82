#include "mb_random_model.hpp"

#include <Eigen/Geometry>

#include <sstream>

namespace pemo::multibody::test {

namespace {

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Eigen::Vector3d randomUnit(std::mt19937& rng) {
  Eigen::Vector3d v;
  do {
    v = Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
  } while (v.norm() < 0.2);
  return v.normalized();
}

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  return Eigen::Quaterniond(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1),
                            uniform(rng, -1, 1))
      .normalized()
      .toRotationMatrix();
}

// Principal moments that satisfy the triangle inequality with margin.
Eigen::Vector3d randomPrincipal(std::mt19937& rng) {
  const double a = uniform(rng, 0.01, 0.2), b = uniform(rng, 0.01, 0.2);
  const double c = uniform(rng, std::abs(a - b) + 0.002, a + b - 0.002);
  return {a, b, c};
}

}  // namespace

Eigen::VectorXd randomVector(std::mt19937& rng, int n, double scale) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = uniform(rng, -scale, scale);
  return v;
}

Model randomModel(std::mt19937& rng, const RandomTreeOptions& options) {
  Model model;
  model.source = "random-tree";
  model.rootLink = "base";
  model.gravity = Eigen::Vector3d(uniform(rng, -2, 2), uniform(rng, -2, 2), -9.81);
  for (int j = 0; j < options.joints; ++j) {
    Joint joint;
    joint.name = "j" + std::to_string(j);
    joint.childLink = "l" + std::to_string(j);
    joint.parent = options.chain ? j - 1 : std::uniform_int_distribution<int>(-1, j - 1)(rng);
    joint.parentLink = joint.parent < 0 ? "base" : "l" + std::to_string(joint.parent);
    const double kind = uniform(rng, 0, 1);
    joint.type = options.prismatic && kind < 0.3 ? JointType::Prismatic : JointType::Revolute;
    joint.continuous = joint.type == JointType::Revolute && kind > 0.8;
    joint.axis = randomUnit(rng);
    joint.origin.linear() = randomRotation(rng);
    joint.origin.translation() =
        Eigen::Vector3d(uniform(rng, -0.4, 0.4), uniform(rng, -0.4, 0.4), uniform(rng, -0.4, 0.4));
    joint.body.mass = uniform(rng, 0.2, 4.0);
    joint.body.com =
        Eigen::Vector3d(uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2));
    const Eigen::Matrix3d r = randomRotation(rng);
    joint.body.inertia = r * randomPrincipal(rng).asDiagonal() * r.transpose();
    if (options.rotors && uniform(rng, 0, 1) < 0.6) {
      joint.actuator.rotorInertia = uniform(rng, 1e-5, 5e-4);
      joint.actuator.gearRatio = uniform(rng, -120, 120);
    }
    model.joints.push_back(joint);
  }
  return model;
}

std::string randomUrdf(std::mt19937& rng, int movable) {
  std::ostringstream x;
  x.precision(17);
  auto rpy = [&] {
    std::ostringstream s;
    s.precision(17);
    s << uniform(rng, -3, 3) << ' ' << uniform(rng, -1.5, 1.5) << ' ' << uniform(rng, -3, 3);
    return s.str();
  };
  auto xyz = [&](double r) {
    std::ostringstream s;
    s.precision(17);
    s << uniform(rng, -r, r) << ' ' << uniform(rng, -r, r) << ' ' << uniform(rng, -r, r);
    return s.str();
  };
  auto link = [&](const std::string& name) {
    const Eigen::Vector3d p = randomPrincipal(rng);
    x << "<link name=\"" << name << "\"><inertial><origin xyz=\"" << xyz(0.2) << "\" rpy=\""
      << rpy() << "\"/><mass value=\"" << uniform(rng, 0.2, 4) << "\"/><inertia ixx=\"" << p[0]
      << "\" iyy=\"" << p[1] << "\" izz=\"" << p[2]
      << "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n";
  };
  x << "<?xml version=\"1.0\"?>\n<robot name=\"random\">\n";
  link("base");
  std::vector<std::string> links{"base"};
  int fixedCount = 0;
  for (int j = 0; j < movable; ++j) {
    std::string parent =
        links[std::uniform_int_distribution<std::size_t>(0, links.size() - 1)(rng)];
    if (uniform(rng, 0, 1) < 0.5) {  // a fixed joint and link in between
      const std::string f = "f" + std::to_string(fixedCount++);
      link(f);
      x << "<joint name=\"" << f << "_joint\" type=\"fixed\"><parent link=\"" << parent
        << "\"/><child link=\"" << f << "\"/><origin xyz=\"" << xyz(0.3) << "\" rpy=\"" << rpy()
        << "\"/></joint>\n";
      parent = f;
    }
    const std::string name = "m" + std::to_string(j);
    link(name);
    const double kind = uniform(rng, 0, 1);
    const char* type = kind < 0.3 ? "prismatic" : kind < 0.5 ? "continuous" : "revolute";
    const Eigen::Vector3d axis = randomUnit(rng);
    x << "<joint name=\"" << name << "_joint\" type=\"" << type << "\"><parent link=\"" << parent
      << "\"/><child link=\"" << name << "\"/><origin xyz=\"" << xyz(0.3) << "\" rpy=\"" << rpy()
      << "\"/><axis xyz=\"" << axis[0] << ' ' << axis[1] << ' ' << axis[2]
      << "\"/><limit lower=\"-3\" upper=\"3\" effort=\"100\" velocity=\"10\"/></joint>\n";
    links.push_back(name);
    if (uniform(rng, 0, 1) < 0.4) {  // a fixed leaf hanging on a movable link
      const std::string f = "f" + std::to_string(fixedCount++);
      link(f);
      x << "<joint name=\"" << f << "_joint\" type=\"fixed\"><parent link=\"" << name
        << "\"/><child link=\"" << f << "\"/><origin xyz=\"" << xyz(0.3) << "\" rpy=\"" << rpy()
        << "\"/></joint>\n";
    }
  }
  x << "</robot>\n";
  return x.str();
}

}  // namespace pemo::multibody::test
