#include "mb_kdl_reference.hpp"

#include <kdl/chainfksolvervel_recursive.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>

#include <stdexcept>

namespace pemo::multibody::test {

namespace {

KDL::Frame toKdl(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0),
                                  r(2, 1), r(2, 2)),
                    KDL::Vector(t.translation().x(), t.translation().y(), t.translation().z()));
}

KDL::Vector toKdl(const Eigen::Vector3d& v) {
  return KDL::Vector(v.x(), v.y(), v.z());
}

KDL::RigidBodyInertia toKdl(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& i) {
  return KDL::RigidBodyInertia(
      m, toKdl(c), KDL::RotationalInertia(i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2)));
}

Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

const char* kVirtual[6] = {"virtual_tx", "virtual_ty", "virtual_tz",
                           "virtual_rx", "virtual_ry", "virtual_rz"};
const KDL::Joint::JointType kVirtualType[6] = {KDL::Joint::TransX, KDL::Joint::TransY,
                                               KDL::Joint::TransZ, KDL::Joint::RotX,
                                               KDL::Joint::RotY,   KDL::Joint::RotZ};

}  // namespace

KdlReference::KdlReference(const Model& model, int wrenchJoint) : model_(model) {
  std::vector<Element> elements;
  for (const Joint& j : model.joints) {
    elements.push_back({j.name, j.parent < 0 ? model.rootLink : j.childLink, j.childLink,
                        j.type == JointType::Revolute ? 1 : 2, j.origin, j.axis, j.body.mass,
                        j.body.com, j.body.inertia});
    if (j.parent >= 0) elements.back().parent = model.joints[j.parent].childLink;
  }
  build(elements, model.rootLink, wrenchJoint);
}

KdlReference::KdlReference(const urdf::ModelInterface& urdf, const Model& model, int wrenchJoint)
    : model_(model) {
  std::vector<Element> elements;
  // Depth-first from the root so parents come before children.
  std::vector<urdf::LinkConstSharedPtr> stack{urdf.getRoot()};
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    for (const urdf::JointSharedPtr& uj : link->child_joints) {
      const urdf::LinkConstSharedPtr child = urdf.getLink(uj->child_link_name);
      Element e;
      e.name = uj->name;
      e.parent = link->name;
      e.child = child->name;
      e.type = uj->type == urdf::Joint::PRISMATIC                                           ? 2
               : (uj->type == urdf::Joint::REVOLUTE || uj->type == urdf::Joint::CONTINUOUS) ? 1
                                                                                            : 0;
      e.origin = toEigen(uj->parent_to_joint_origin_transform);
      e.axis = Eigen::Vector3d(uj->axis.x, uj->axis.y, uj->axis.z);
      e.mass = 0.0;
      e.com.setZero();
      e.inertia.setZero();
      if (child->inertial) {
        const urdf::Inertial& in = *child->inertial;
        const Eigen::Isometry3d frame = toEigen(in.origin);
        Eigen::Matrix3d i;
        i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
        e.mass = in.mass;
        e.com = frame.translation();
        e.inertia = frame.linear() * i * frame.linear().transpose();
      }
      elements.push_back(e);
      stack.push_back(child);
    }
  }
  build(elements, urdf.getRoot()->name, wrenchJoint);
}

void KdlReference::build(const std::vector<Element>& elements, const std::string& root,
                         int wrenchJoint) {
  root_ = root;
  tree_ = KDL::Tree(root);
  if (wrenchJoint >= 0) wrenchJointName_ = model_.joints[wrenchJoint].name;
  auto add = [&](const KDL::Segment& s, const std::string& hook) {
    if (!tree_.addSegment(s, hook)) throw std::runtime_error("KDL: cannot add " + s.getName());
  };
  for (const Element& e : elements) {
    const KDL::Vector axisInParent = toKdl(e.origin.linear() * e.axis);
    const KDL::RigidBodyInertia inertia = toKdl(e.mass, e.com, e.inertia);
    std::string hook = e.parent;
    KDL::Frame origin = toKdl(e.origin);
    KDL::Vector axis = axisInParent;
    if (e.name == wrenchJointName_) {
      // Virtual joints at the joint's origin frame; the real joint then sits at identity.
      add(KDL::Segment("virtual_origin", KDL::Joint("virtual_fixed", KDL::Joint::None), origin),
          hook);
      hook = "virtual_origin";
      for (int v = 0; v < 6; ++v) {
        const std::string seg = std::string(kVirtual[v]) + "_link";
        add(KDL::Segment(seg, KDL::Joint(kVirtual[v], kVirtualType[v])), hook);
        hook = seg;
      }
      origin = KDL::Frame::Identity();
      axis = toKdl(e.axis);
    }
    KDL::Joint joint(e.name, KDL::Joint::None);
    if (e.type == 1) joint = KDL::Joint(e.name, origin.p, axis, KDL::Joint::RotAxis);
    if (e.type == 2) joint = KDL::Joint(e.name, origin.p, axis, KDL::Joint::TransAxis);
    add(KDL::Segment(e.child, joint, origin, inertia), hook);

    // The rotor of a model joint: a massless segment on the same parent, same origin and axis.
    const auto found = std::find_if(model_.joints.begin(), model_.joints.end(),
                                    [&](const Joint& j) { return j.name == e.name; });
    if (found != model_.joints.end() && found->actuator.rotorInertia != 0.0) {
      const Eigen::Matrix3d ir = found->actuator.rotorInertia * e.axis * e.axis.transpose();
      add(KDL::Segment(e.name + "_rotor",
                       KDL::Joint(e.name + "_rotor", origin.p, axis, KDL::Joint::RotAxis), origin,
                       toKdl(0.0, Eigen::Vector3d::Zero(), ir)),
          hook);
    }
  }
  for (const auto& [name, element] : tree_.getSegments()) {
    const KDL::Joint& j = GetTreeElementSegment(element).getJoint();
    if (j.getType() != KDL::Joint::None) qnr_[j.getName()] = GetTreeElementQNr(element);
  }
}

KDL::JntArray KdlReference::positions(const Eigen::VectorXd& q) const {
  KDL::JntArray kq(tree_.getNrOfJoints());
  for (const auto& [name, value] : model_.locked) {
    const auto it = qnr_.find(name);
    if (it != qnr_.end()) kq(it->second) = value;
  }
  for (int j = 0; j < model_.nq(); ++j) kq(qnr_.at(model_.joints[j].name)) = q[j];
  return kq;
}

Eigen::Isometry3d KdlReference::linkPose(const Eigen::VectorXd& q, const std::string& link) const {
  // Walk up from the link composing Segment::pose(q), the same poses KDL's RNE uses.
  const KDL::JntArray kq = positions(q);
  KDL::Frame f = KDL::Frame::Identity();
  for (auto it = tree_.getSegment(link); it != tree_.getRootSegment();
       it = GetTreeElementParent(it->second)) {
    const KDL::Segment& seg = GetTreeElementSegment(it->second);
    const double qj =
        seg.getJoint().getType() == KDL::Joint::None ? 0.0 : kq(GetTreeElementQNr(it->second));
    f = seg.pose(qj) * f;
  }
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = f.M(r, c);
    t.translation()[r] = f.p[r];
  }
  return t;
}

KdlReference::FrameMotion KdlReference::frameMotion(const Eigen::VectorXd& q,
                                                    const Eigen::VectorXd& qd,
                                                    const Eigen::VectorXd& qdd,
                                                    const std::string& link,
                                                    const Eigen::Isometry3d& placement) const {
  KDL::Chain chain;
  if (!tree_.getChain(root_, link, chain)) throw std::runtime_error("KDL: no chain to " + link);
  chain.addSegment(KDL::Segment("frame", KDL::Joint(KDL::Joint::None), toKdl(placement)));
  const unsigned n = chain.getNrOfJoints();
  KDL::JntArray cq(n), cqd(n), cqdd(n);
  std::vector<int> column;  // model joint of each chain joint, -1 = locked
  for (const KDL::Segment& seg : chain.segments) {
    const KDL::Joint& j = seg.getJoint();
    if (j.getType() == KDL::Joint::None) continue;
    const unsigned k = static_cast<unsigned>(column.size());
    const auto held = model_.locked.find(j.getName());
    if (held != model_.locked.end()) {
      cq(k) = held->second;
      column.push_back(-1);
      continue;
    }
    const int m = model_.jointIndex(j.getName());
    cq(k) = q[m];
    cqd(k) = qd[m];
    cqdd(k) = qdd[m];
    column.push_back(m);
  }
  FrameMotion r;
  KDL::FrameVel fv;
  KDL::ChainFkSolverVel_recursive(chain).JntToCart(KDL::JntArrayVel(cq, cqd), fv);
  KDL::Jacobian jac(n);
  KDL::ChainJntToJacSolver(chain).JntToJac(cq, jac);
  KDL::Twist jdotqd;
  KDL::ChainJntToJacDotSolver(chain).JntToJacDot(KDL::JntArrayVel(cq, cqd), jdotqd);
  r.pose = Eigen::Isometry3d::Identity();
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) r.pose.linear()(a, b) = fv.M.R(a, b);
    r.pose.translation()[a] = fv.p.p[a];
    r.velocity[a] = fv.p.v[a];
    r.velocity[3 + a] = fv.M.w[a];
  }
  r.jacobian = Eigen::MatrixXd::Zero(6, model_.nq());
  Eigen::Matrix<double, 6, 1> jqdd = Eigen::Matrix<double, 6, 1>::Zero();
  for (unsigned k = 0; k < n; ++k) {
    if (column[k] < 0) continue;
    for (int a = 0; a < 6; ++a) r.jacobian(a, column[k]) = jac(a, k);
    for (int a = 0; a < 6; ++a) jqdd[a] += jac(a, k) * cqdd(k);
  }
  for (int a = 0; a < 6; ++a) r.acceleration[a] = jqdd[a] + jdotqd[a];
  return r;
}

KdlReference::Result KdlReference::inverseDynamics(const Eigen::VectorXd& q,
                                                   const Eigen::VectorXd& qd,
                                                   const Eigen::VectorXd& qdd) const {
  const unsigned n = tree_.getNrOfJoints();
  KDL::JntArray kq(n), kqd(n), kqdd(n), tau(n);
  for (const auto& [name, value] : model_.locked) {
    const auto it = qnr_.find(name);
    if (it != qnr_.end()) kq(it->second) = value;
  }
  for (int j = 0; j < model_.nq(); ++j) {
    const Joint& joint = model_.joints[j];
    const int k = qnr_.at(joint.name);
    kq(k) = q[j];
    kqd(k) = qd[j];
    kqdd(k) = qdd[j];
    const auto rotor = qnr_.find(joint.name + "_rotor");
    if (rotor != qnr_.end()) {
      const double i = joint.actuator.gearRatio;
      kq(rotor->second) = i * q[j];
      kqd(rotor->second) = i * qd[j];
      kqdd(rotor->second) = i * qdd[j];
    }
  }
  KDL::TreeIdSolver_RNE solver(tree_, toKdl(model_.gravity));
  if (solver.CartToJnt(kq, kqd, kqdd, KDL::WrenchMap(), tau) < 0) {
    throw std::runtime_error("KDL TreeIdSolver_RNE failed");
  }
  Result r;
  r.tau.resize(model_.nq());
  for (int j = 0; j < model_.nq(); ++j) {
    const Joint& joint = model_.joints[j];
    r.tau[j] = tau(qnr_.at(joint.name));
    const auto rotor = qnr_.find(joint.name + "_rotor");
    if (rotor != qnr_.end()) r.tau[j] += joint.actuator.gearRatio * tau(rotor->second);
  }
  r.wrench.setZero();
  if (!wrenchJointName_.empty()) {
    for (int v = 0; v < 6; ++v) r.wrench[v] = tau(qnr_.at(kVirtual[v]));
  }
  return r;
}

}  // namespace pemo::multibody::test
