#pragma once
// Orocos KDL as the independent reference: a KDL tree built from a pemo Model or straight from
// urdfdom (fixed joints left to KDL), with rotors as extra segments turning at i*q on the
// joint's parent, and optionally six massless virtual joints TransX..RotZ at one joint's origin
// whose generalized forces at zero displacement are that joint's wrench W_J.

#include <Eigen/Core>

#include <urdf_model/model.h>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>

#include <map>
#include <string>
#include <vector>

#include "pemo/multibody/model.hpp"

namespace pemo::multibody::test {

class KdlReference {
 public:
  /// From a Model (rotors included); wrenchJoint = index or -1.
  KdlReference(const Model& model, int wrenchJoint);
  /// From urdfdom's parse of the same file the Model was loaded from; actuators and locked
  /// values are taken from @p model, everything else from @p urdf.
  KdlReference(const urdf::ModelInterface& urdf, const Model& model, int wrenchJoint);

  struct Result {
    Eigen::VectorXd tau;                 // in Model joint order, rotors folded in
    Eigen::Matrix<double, 6, 1> wrench;  // of wrenchJoint (zero if none)
  };
  Result inverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                         const Eigen::VectorXd& qdd) const;
  /// Motion of a frame fixed to a KDL segment (= link), from KDL's chain solvers: pose,
  /// hybrid twist and Jacobian (model joint columns), and J qdd + Jdot qd.
  struct FrameMotion {
    Eigen::Isometry3d pose;
    Eigen::Matrix<double, 6, 1> velocity, acceleration;  // (linear, angular)
    Eigen::MatrixXd jacobian;                            // 6 x N
  };
  FrameMotion frameMotion(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const Eigen::VectorXd& qdd, const std::string& link,
                          const Eigen::Isometry3d& placement) const;
  /// Pose of the KDL segment (= link) @p link in the root frame at positions @p q.
  Eigen::Isometry3d linkPose(const Eigen::VectorXd& q, const std::string& link) const;

 private:
  struct Element {
    std::string name, parent, child;  // joint name, parent segment, child segment
    int type;                         // 0 fixed, 1 revolute, 2 prismatic
    Eigen::Isometry3d origin;
    Eigen::Vector3d axis;
    double mass;
    Eigen::Vector3d com;
    Eigen::Matrix3d inertia;  // about the COM, child frame
  };
  void build(const std::vector<Element>& elements, const std::string& root, int wrenchJoint);

  const Model& model_;
  std::string root_;
  KDL::Tree tree_;
  KDL::JntArray positions(const Eigen::VectorXd& q) const;
  std::map<std::string, int> qnr_;
  std::string wrenchJointName_;
};

}  // namespace pemo::multibody::test
