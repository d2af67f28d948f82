#include "pemo/spline/joint_trajectory.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "pemo/core/error.hpp"

namespace pemo::spline {
namespace {

void checkFinalTime(double finalTime) {
  if (!(std::isfinite(finalTime) && finalTime > 0.0)) {
    throw InputError("spline: final time " + std::to_string(finalTime) +
                     " must be positive and finite");
  }
}

void checkOrder(int order) {
  if (order < 0 || order > kMaxDerivativeOrder) {
    throw InputError("spline: trajectory derivative order " + std::to_string(order) +
                     " outside 0.." + std::to_string(kMaxDerivativeOrder));
  }
}

void checkSize(const char* what, Eigen::Index rows, Eigen::Index cols, Eigen::Index wantRows,
               Eigen::Index wantCols) {
  if (rows != wantRows || cols != wantCols) {
    throw InputError(std::string("spline: ") + what + " is " + std::to_string(rows) + " x " +
                     std::to_string(cols) + ", expected " + std::to_string(wantRows) + " x " +
                     std::to_string(wantCols));
  }
}

}  // namespace

JointTrajectory::JointTrajectory(BSplineBasis basis, Eigen::MatrixXd controlPoints,
                                 double finalTime)
    : basis_(std::move(basis)), controlPoints_(std::move(controlPoints)), finalTime_(finalTime) {
  if (basis_.degree() < 1) throw InputError("spline: a trajectory needs degree ≥ 1");
  if (controlPoints_.rows() < 1) throw InputError("spline: a trajectory needs at least one joint");
  checkSize("control point matrix", controlPoints_.rows(), controlPoints_.cols(),
            controlPoints_.rows(), basis_.numControlPoints());
  if (!controlPoints_.allFinite()) throw InputError("spline: control points are not finite");
  checkFinalTime(finalTime_);
}

void JointTrajectory::setControlPoints(const Eigen::Ref<const Eigen::MatrixXd>& controlPoints) {
  checkSize("control point matrix", controlPoints.rows(), controlPoints.cols(),
            controlPoints_.rows(), controlPoints_.cols());
  controlPoints_ = controlPoints;
}

void JointTrajectory::setFinalTime(double finalTime) {
  checkFinalTime(finalTime);
  finalTime_ = finalTime;
}

void JointTrajectory::evaluate(double t, Eigen::Ref<Eigen::VectorXd> q,
                               Eigen::Ref<Eigen::VectorXd> qd,
                               Eigen::Ref<Eigen::VectorXd> qdd) const {
  const int joints = numJoints();
  checkSize("q", q.rows(), 1, joints, 1);
  checkSize("qd", qd.rows(), 1, joints, 1);
  checkSize("qdd", qdd.rows(), 1, joints, 1);
  BasisDerivatives ders;
  const int span = basis_.evaluate(t / finalTime_, 2, ders);
  const int first = span - basis_.degree();
  q.setZero();
  qd.setZero();
  qdd.setZero();
  for (int r = 0; r <= basis_.degree(); ++r) {
    const auto column = controlPoints_.col(first + r);
    q += ders(0, r) * column;
    qd += ders(1, r) * column;
    qdd += ders(2, r) * column;
  }
  qd /= finalTime_;
  qdd /= finalTime_ * finalTime_;
}

void JointTrajectory::derivativeAtTau(double tau, int order,
                                      Eigen::Ref<Eigen::VectorXd> out) const {
  checkOrder(order);
  checkSize("output", out.rows(), 1, numJoints(), 1);
  BasisDerivatives ders;
  const int span = basis_.evaluate(tau, order, ders);
  const int first = span - basis_.degree();
  out.setZero();
  for (int r = 0; r <= basis_.degree(); ++r) out += ders(order, r) * controlPoints_.col(first + r);
  out /= std::pow(finalTime_, order);
}

void JointTrajectory::derivative(double t, int order, Eigen::Ref<Eigen::VectorXd> out) const {
  derivativeAtTau(t / finalTime_, order, out);
}

Eigen::VectorXd JointTrajectory::position(double t) const {
  Eigen::VectorXd out(numJoints());
  derivative(t, 0, out);
  return out;
}

Eigen::VectorXd JointTrajectory::velocity(double t) const {
  Eigen::VectorXd out(numJoints());
  derivative(t, 1, out);
  return out;
}

Eigen::VectorXd JointTrajectory::acceleration(double t) const {
  Eigen::VectorXd out(numJoints());
  derivative(t, 2, out);
  return out;
}

void JointTrajectory::checkGrid(const SampledBasis& samples, int order) const {
  checkOrder(order);
  if (order > samples.maxOrder()) {
    throw InputError("spline: sampled basis holds derivatives up to order " +
                     std::to_string(samples.maxOrder()) + ", " + std::to_string(order) +
                     " requested");
  }
  if (samples.degree != basis_.degree() || samples.N[0].cols() != basis_.numControlPoints() ||
      !samples.N[order].isCompressed()) {
    throw InputError("spline: sampled basis does not belong to this trajectory's basis");
  }
}

void JointTrajectory::derivative(const SampledBasis& samples, int order,
                                 Eigen::Ref<Eigen::MatrixXd> out) const {
  checkGrid(samples, order);
  checkSize("output", out.rows(), out.cols(), numJoints(), samples.numSamples());
  const double scale = 1.0 / std::pow(finalTime_, order);
  const SampledBasis::Matrix& matrix = samples.N[order];
  const int joints = numJoints();
  const double* values = matrix.valuePtr();
  const int* columns = matrix.innerIndexPtr();
  const int* rowStart = matrix.outerIndexPtr();
  // Column k of D Nᵀ is Σ_j N(k, j) D.col(j) over row k's p + 1 entries. Plain loops over the
  // compressed arrays: with J ≈ 3, Eigen's dynamic-size column expressions cost more than the
  // arithmetic.
  for (int k = 0; k < matrix.outerSize(); ++k) {
    double* column = out.col(k).data();
    for (int i = 0; i < joints; ++i) column[i] = 0.0;
    for (int e = rowStart[k]; e < rowStart[k + 1]; ++e) {
      const double weight = values[e] * scale;
      const double* point = controlPoints_.col(columns[e]).data();
      for (int i = 0; i < joints; ++i) column[i] += weight * point[i];
    }
  }
}

void JointTrajectory::evaluate(const SampledBasis& samples, Eigen::Ref<Eigen::MatrixXd> q,
                               Eigen::Ref<Eigen::MatrixXd> qd,
                               Eigen::Ref<Eigen::MatrixXd> qdd) const {
  derivative(samples, 0, q);
  derivative(samples, 1, qd);
  derivative(samples, 2, qdd);
}

BasisRow JointTrajectory::controlPointSensitivity(double t, int order) const {
  checkOrder(order);
  BasisDerivatives ders;
  const int span = basis_.evaluate(t / finalTime_, order, ders);
  BasisRow row;
  row.first = span - basis_.degree();
  row.size = basis_.degree() + 1;
  const double scale = 1.0 / std::pow(finalTime_, order);
  for (int r = 0; r < row.size; ++r) row.value[r] = ders(order, r) * scale;
  return row;
}

void JointTrajectory::finalTimeSensitivity(double tau, int order,
                                           Eigen::Ref<Eigen::VectorXd> out) const {
  derivativeAtTau(tau, order, out);
  out *= -order / finalTime_;
}

void JointTrajectory::finalTimeSensitivity(const SampledBasis& samples, int order,
                                           Eigen::Ref<Eigen::MatrixXd> out) const {
  derivative(samples, order, out);
  out *= -order / finalTime_;
}

}  // namespace pemo::spline
