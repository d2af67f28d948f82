#pragma once

/// @file piecewise_motion.hpp
/// The motion between the points of a given trajectory, as `pemo verify` assumes a controller
/// plays it: piecewise polynomials in t, one per interval and joint.

#include <vector>

#include <Eigen/Core>

#include "trajectory_input.hpp"

namespace pemo::app {

/// How the points are joined; the richest the file allows.
enum class Interpolation {
  QuinticHermite,  ///< positions, velocities and accelerations given: C2, through all three
  CubicHermite,    ///< positions and velocities: C1, through both
  NaturalCubic,    ///< positions only: C2 cubic spline with zero acceleration at both ends
};

const char* toString(Interpolation method);

class PiecewiseMotion {
 public:
  /// Interpolates @p given by the method its fields allow.
  explicit PiecewiseMotion(const GivenTrajectory& given);

  Interpolation method() const { return method_; }
  int numJoints() const { return static_cast<int>(coefficients_.front().rows()); }
  const Eigen::VectorXd& knots() const { return t_; }

  /// Derivatives 0..3 of q at time t in [t_0, t_N] [s]; each out vector has numJoints() rows.
  /// At a given point's time the interval that starts there is used.
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                Eigen::Ref<Eigen::VectorXd> qdd, Eigen::Ref<Eigen::VectorXd> qddd) const;

 private:
  Interpolation method_;
  Eigen::VectorXd t_;
  /// Per interval k: J x 6 coefficients of (t - t_k)^0..5.
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, 6>> coefficients_;
};

}  // namespace pemo::app
