#pragma once

/// @file task_spec.hpp
/// A point-to-point task as the user specified it, after validation: what a problem file says,
/// in model joint order and SI units.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/multibody/load_options.hpp"
#include "pemo/solvers/solver_options.hpp"
#include "pemo/tasks/cost_parameter.hpp"

namespace pemo::tasks {

/// The final time t_f: fixed, or a variable of the optimization with bounds.
struct FinalTime {
  bool free = false;
  double value = 1.0;    ///< [s] the fixed t_f, or the initial guess when free
  double lower = 0.01;   ///< [s] bound when free
  double upper = 100.0;  ///< [s] bound when free
};

/// B-spline parameterization and constraint sampling.
struct TrajectorySpec {
  int degree = 4;
  int controlPoints = 20;            ///< per joint
  int samples = 100;                 ///< K, constraint and quadrature samples incl. both ends
  bool zeroEndAcceleration = false;  ///< also q̈(0) = q̈(t_f) = 0
  FinalTime finalTime;
  /// Standard deviation [rad | m] of Gaussian noise added to the free control points of the
  /// initial guess (0 = the paper's guess as is); for `pemo bench --starts`.
  double initialPerturbation = 0.0;
  unsigned seed = 1;  ///< of that noise
};

/// Which limits become constraints (eqs. (12)-(14)) and how. By default positions and
/// velocities are bounded through the convex hull of the control points of q (variable bounds)
/// and of q̇'s hodograph (linear rows): the limits then hold everywhere, not only at samples,
/// with far fewer rows than sampling, which SLSQP's dense subproblem pays for per row. The hull
/// is conservative (on the paper arm it gives up part of the vertical torque); the paper's
/// sampled form of (12)-(13) is available. Torques (14) have no hull form: always sampled, and
/// refinement takes care of the stretches between samples.
struct ConstraintSpec {
  bool position = false;     ///< q_min <= q <= q_max at the samples
  bool velocity = false;     ///< |q̇| <= q̇_max at the samples
  bool torque = true;        ///< |τ| <= τ_max at the samples
  bool positionHull = true;  ///< control points of q within [q_min, q_max]
  bool velocityHull = true;  ///< control points of q̇ within [-q̇_max, q̇_max]
};

/// Limits actually used, model joint order (URDF `<limit>` unless overridden).
struct LimitSet {
  Eigen::VectorXd lower, upper;  ///< [rad | m]; ±inf for continuous joints
  Eigen::VectorXd velocity;      ///< [rad/s | m/s] > 0
  Eigen::VectorXd effort;        ///< [N m | N] > 0
  /// [rad/s^2 | m/s^2] and [rad/s^3 | m/s^3], > 0; +inf (or empty: none at all) where the
  /// joint has no such limit. Held for every t through the hodographs' control points.
  Eigen::VectorXd acceleration, jerk;
};

/// A point the initial guess passes through at normalized time `time` in (0, 1).
struct SupportPoint {
  double time = 0.5;
  Eigen::VectorXd q;  ///< model joint order
};

/// A pose of a link (or of a point on it) to reach: its position and optionally its orientation,
/// in the root frame, each within a tolerance (0 = exactly).
struct PoseTarget {
  std::string link;                                    ///< URDF link name
  Eigen::Vector3d point = Eigen::Vector3d::Zero();     ///< [m] the point, in the link frame
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m] where the point must be
  bool hasOrientation = false;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< the link frame's, when given
  double positionTolerance = 0.0;  ///< [m] per axis: |p_i - position_i| <= tolerance
  /// [rad] per axis of the rotation error: |sin(angle) axis_i| <= sin(tolerance).
  double orientationTolerance = 0.0;
};

/// A point on a link kept for every t inside an axis-aligned box or on one side of a plane
/// (a table, a wall), in the root frame.
struct WorkspaceBound {
  std::string link;                                 ///< URDF link name
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< [m] the point, in the link frame
  bool box = false;  ///< box (lower, upper) or plane (normal, offset)
  Eigen::Vector3d lower = Eigen::Vector3d::Zero();    ///< [m] box corner; -inf: no bound
  Eigen::Vector3d upper = Eigen::Vector3d::Zero();    ///< [m] box corner; +inf: no bound
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< plane: unit normal to the kept side
  double offset = 0.0;                                ///< [m] plane: normal · p >= offset is kept
};

/// Smallest normalized time between a free via point and its neighbours (0, 1, the other via
/// points in the file's order): two via points at one time would be one over-determined point.
inline constexpr double kViaTimeGap = 0.01;

/// What the motion passes through at a normalized time (a via point): a link pose (its point's
/// position, optionally its orientation, within the pose's tolerances), or joint values.
struct ViaPoint {
  double time = 0.5;  ///< normalized time in (0, 1); with freeTime, the initial guess of it
  /// The time is a variable of the problem (no `time` in the file), kept kViaTimeGap from its
  /// neighbours in the file's order.
  bool freeTime = false;
  /// The link pose; an empty `pose.link` makes this a joint via point.
  PoseTarget pose;
  /// [rad | m] model order, NaN for the joints it leaves free (a joint via point only).
  Eigen::VectorXd q;
  double jointTolerance = 0.0;  ///< [rad | m] per joint: |q_i(τ) - q_i| <= jointTolerance
  bool isJoints() const { return pose.link.empty(); }
};

/// The cost: a plugin name or path and its parameters (a JSON object).
struct CostSpec {
  std::string plugin;
  std::string parametersJson = "{}";
  ParameterLocations where;  ///< of the parameters in the problem file, for messages
};

/// Dense-grid verification after a solve and optional refinement.
struct VerifySpec {
  int density = 10;         ///< dense grid has density * (samples - 1) + 1 points
  bool refine = true;       ///< constrain the grid of violated intervals and solve again
  int maxRounds = 8;        ///< refinement rounds at most
  double tolerance = 1e-6;  ///< normalized violation accepted on the dense grid
};

/// Where a backend that takes second derivatives (Ipopt) gets them, and what NLopt's SLSQP scales
/// its variables by (nlopt.precondition; without a Hessian it runs unscaled).
enum class HessianApproximation {
  LimitedMemory,   ///< the backend's own limited-memory quasi-Newton (Ipopt's L-BFGS)
  PartitionedSr1,  ///< one SR1 matrix per sample, from pemo (see PointToPointProblem)
  Exact,           ///< the exact Lagrangian Hessian, from pemo (see PointToPointProblem)
};

/// Solving from several starts (problem file `solver.starts`, `solver.start_perturbation`):
/// start 0 is the task's own initial guess, start k >= 1 that guess with Gaussian noise of
/// `perturbation` on its free control points, seed trajectory.seed + k - 1. The best certified
/// optimum over all starts is kept.
struct StartsSpec {
  int count = 1;               ///< number of starts, >= 1
  double perturbation = 0.05;  ///< [rad | m] standard deviation of the noise of starts k >= 1
};

/// Everything needed to build and solve the task except the model itself.
struct TaskSpec {
  std::string file;             ///< the problem file (for messages and relative paths)
  std::string name;             ///< problem name (file stem unless `name:` is given)
  std::string urdf;             ///< absolute path of the URDF
  multibody::LoadOptions load;  ///< active/locked joints, gravity, actuator overrides
  TrajectorySpec trajectory;
  /// q0, q_tf, model joint order; with startPose, start is the inverse-kinematics solution of
  /// it, held as every joint start is; with goalPose, goal is the inverse-kinematics solution the
  /// initial guess ends at, and q(t_f) is free under the pose rows.
  Eigen::VectorXd start, goal;
  bool hasStartPose = false;
  PoseTarget startPose;
  bool hasGoalPose = false;
  PoseTarget goalPose;
  std::vector<WorkspaceBound> workspace;
  std::vector<ViaPoint> viaPoints;
  std::vector<SupportPoint> supports;
  LimitSet limits;
  ConstraintSpec constraints;
  CostSpec cost;
  std::string solver = "slsqp";          ///< backend name
  solvers::SolverOptions solverOptions;  ///< without callback
  /// Central finite differences instead of the exact derivatives; kept only so `pemo bench`
  /// can show what exact derivatives buy.
  bool finiteDifferences = false;
  /// `solver.derivatives: check`: before solving, compare the cost plugin's derivatives with
  /// central differences (cost_check.hpp) and stop on a mismatch; the solve uses exact ones.
  bool checkCostDerivatives = false;
  HessianApproximation hessian = HessianApproximation::Exact;
  StartsSpec starts;
  VerifySpec verify;
};

}  // namespace pemo::tasks
