#include "pemo/multibody/urdf_visuals.hpp"

#include <urdf_model/model.h>

#include <map>
#include <utility>

#include "pemo/core/atomic_file.hpp"
#include "pemo/core/error.hpp"
#include "pemo/multibody/urdf.hpp"
#include "urdf_parse.hpp"

namespace pemo::multibody {
namespace {

VisualShape shapeOf(const urdf::Visual& visual, const urdf::ModelInterface& urdf) {
  VisualShape shape;
  shape.pose = detail::toIsometry(visual.origin);
  const urdf::Geometry& g = *visual.geometry;
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(g);
      shape.type = ShapeType::Box;
      shape.size << box.dim.x, box.dim.y, box.dim.z;
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      shape.type = ShapeType::Cylinder;
      shape.size << c.radius, c.radius, c.length;
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(g);
      shape.type = ShapeType::Sphere;
      shape.size.setConstant(s.radius);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      shape.type = ShapeType::Mesh;
      shape.mesh = m.filename;
      shape.size << m.scale.x, m.scale.y, m.scale.z;
      break;
    }
  }
  // A <material> may be defined once at the top of the file and named in the visual.
  urdf::MaterialConstSharedPtr material = visual.material;
  if (!material && !visual.material_name.empty()) material = urdf.getMaterial(visual.material_name);
  if (material && material->texture_filename.empty())
    shape.rgba << material->color.r, material->color.g, material->color.b, material->color.a;
  return shape;
}

}  // namespace

std::vector<LinkVisual> loadUrdfVisuals(const std::string& path, const Model& model) {
  const urdf::ModelInterfaceSharedPtr urdf =
      detail::parseWithUrdfdom(readTextFile(path, kMaxUrdfBytes), path);
  std::map<std::string, int> bodyOfJoint;
  for (int j = 0; j < model.nq(); ++j) {
    const std::string& name = model.joints[static_cast<std::size_t>(j)].name;
    const auto joint = urdf->getJoint(name);
    if (!joint || !detail::isMovable(*joint))
      throw InputError(path + ": has no movable joint '" + name + "' of the model");
    bodyOfJoint[name] = j;
  }

  std::vector<LinkVisual> links;
  // Explicit stack, children pushed in reverse: depth first in urdfdom's order.
  std::vector<std::pair<const urdf::Link*, LinkVisual>> pending;
  LinkVisual root;
  pending.emplace_back(urdf->getRoot().get(), root);
  while (!pending.empty()) {
    auto [link, visual] = std::move(pending.back());
    pending.pop_back();
    visual.link = link->name;
    for (const auto& v : link->visual_array)
      if (v && v->geometry) visual.shapes.push_back(shapeOf(*v, *urdf));
    if (link->inertial && link->inertial->mass > 0.0) {
      const auto& p = link->inertial->origin.position;
      visual.centerOfMass << p.x, p.y, p.z;
    }
    for (auto it = link->child_joints.rbegin(); it != link->child_joints.rend(); ++it) {
      const urdf::Joint& joint = **it;
      const Eigen::Isometry3d origin = detail::toIsometry(joint.parent_to_joint_origin_transform);
      visual.childOrigins.insert(visual.childOrigins.begin(), origin.translation());
      LinkVisual child;
      if (const auto body = bodyOfJoint.find(joint.name); body != bodyOfJoint.end()) {
        child.body = body->second;  // the child link frame is the subsystem frame
      } else {
        child.body = visual.body;
        child.bodyFromLink = visual.bodyFromLink * origin;
        if (detail::isMovable(joint)) {
          const auto held = model.locked.find(joint.name);
          const double q = held == model.locked.end() ? 0.0 : held->second;
          const JointType type =
              joint.type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
          const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
          child.bodyFromLink = child.bodyFromLink * detail::motion(type, axis.normalized(), q);
        }
      }
      pending.emplace_back(urdf->getLink(joint.child_link_name).get(), std::move(child));
    }
    links.push_back(std::move(visual));
  }
  return links;
}

}  // namespace pemo::multibody
