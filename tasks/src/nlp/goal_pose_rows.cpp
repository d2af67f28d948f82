// A goal given as a link pose frees the goal's control points d_{n-1} (= q(t_f)): the pose
// residual of q(t_f) within its tolerances, and the rest conditions that fixed control points
// held before, d_{n-2} = d_{n-1} (q̇(t_f) = 0) and with zero end acceleration d_{n-3} = d_{n-1}.
// The pose rows are curved in d_{n-1} and add their exact second derivatives; the rest rows
// are linear.

#include "nlp/constraint_sets.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/frame_kinematics.hpp"
#include "pose_error.hpp"

namespace pemo::tasks::detail {
namespace {

class GoalPoseRows final : public ConstraintSet {
 public:
  explicit GoalPoseRows(const ConstraintContext& c)
      : model_(c.model), variables_(c.variables), target_(c.spec.goalPose) {
    if (!c.spec.hasGoalPose) return;
    data_ = std::make_unique<multibody::Data>(c.model);
    kin_ = std::make_unique<multibody::FrameKinematics>(c.model);
    frame_ = targetFrame(c.model, target_);
    const int J = variables_.numJoints();
    const int last = variables_.basis().numControlPoints() - 1;
    const auto& boundary = variables_.boundary();
    for (int row = 0; row < poseResidualSize(target_); ++row) {
      const RowBounds bounds = poseResidualBounds(target_, row);
      addRow(variables_.numSamples(), bounds.lower, bounds.upper);
      for (int i = 0; i < J; ++i) addEntry(row, boundary.freeIndex(i, last));
    }
    for (int i = 0; i < J; ++i)
      for (int j = 0; j <= i; ++j)
        addHessianEntry(boundary.freeIndex(i, last), boundary.freeIndex(j, last));
    q_.resize(J);
    r_.resize(poseResidualSize(target_));
    G_.resize(poseResidualSize(target_), J);
    H_.resize(J, J);
    scratch_.resize(J, J);
  }

  void values(const SampleState& state, const Scatter& c) const override {
    if (numRows() == 0) return;
    evaluate(state);
    poseResidual(target_, kin_->pose, r_);
    for (int row = 0; row < numRows(); ++row) c[static_cast<std::size_t>(row)] = r_[row];
  }

  void jacobian(const SampleState& state, const Scatter& values) const override {
    if (numRows() == 0) return;
    evaluate(state);
    poseResidualJacobian(target_, *kin_, G_);
    const int J = variables_.numJoints();
    for (int row = 0; row < numRows(); ++row)
      for (int i = 0; i < J; ++i) values[static_cast<std::size_t>(row * J + i)] = G_(row, i);
  }

  Key key(int row) const override { return {row, 1.0}; }

  void addSecondDerivatives(const SampleState& state, const Eigen::VectorXd& lambda,
                            const Scatter& values) const override {
    if (numRows() == 0) return;
    evaluate(state);
    H_.setZero();
    addPoseResidualHessian(model_, target_, *kin_, lambda, H_, scratch_);
    std::size_t e = 0;
    for (int i = 0; i < variables_.numJoints(); ++i)
      for (int j = 0; j <= i; ++j) values[e++] += H_(i, j);
  }

 private:
  void evaluate(const SampleState& state) const {
    q_ = state.D.col(state.D.cols() - 1);
    multibody::computeFrameJacobian(model_, *data_, frame_, q_, *kin_);
  }

  const multibody::Model& model_;
  const SplineVariables& variables_;
  const PoseTarget& target_;
  multibody::BodyFrame frame_;
  // Evaluation buffers (made only with a goal pose): the sets are const to the problem, their
  // kinematics is not.
  std::unique_ptr<multibody::Data> data_;
  std::unique_ptr<multibody::FrameKinematics> kin_;
  mutable Eigen::VectorXd q_, r_;
  mutable Eigen::MatrixXd G_, H_, scratch_;
};

class GoalRestRows final : public ConstraintSet {
 public:
  explicit GoalRestRows(const ConstraintContext& c) : variables_(c.variables) {
    const auto& boundary = variables_.boundary();
    if (!boundary.freeGoal()) return;
    const int last = variables_.basis().numControlPoints() - 1;
    for (int i = 0; i < variables_.numJoints(); ++i)
      for (int point = last - boundary.numFixedPerEnd() + 1; point < last; ++point) {
        const int row = numRows();
        rows_.push_back({i, point});
        addRow(variables_.numSamples(), 0.0, 0.0);
        addEntry(row, boundary.freeIndex(i, point));
        addEntry(row, boundary.freeIndex(i, last));
      }
  }

  void values(const SampleState& state, const Scatter& c) const override {
    const auto last = state.D.cols() - 1;
    for (std::size_t row = 0; row < rows_.size(); ++row)
      c[row] = state.D(rows_[row].joint, rows_[row].point) - state.D(rows_[row].joint, last);
  }

  void jacobian(const SampleState& state, const Scatter& values) const override {
    (void)state;
    for (std::size_t row = 0; row < rows_.size(); ++row) {
      values[2 * row] = 1.0;
      values[2 * row + 1] = -1.0;
    }
  }

  Key key(int row) const override {
    const Row& r = rows_[static_cast<std::size_t>(row)];
    return {r.joint, static_cast<double>(r.point)};
  }

 private:
  struct Row {
    int joint;
    int point;
  };
  const SplineVariables& variables_;
  std::vector<Row> rows_;
};

}  // namespace

std::unique_ptr<ConstraintSet> makeGoalPoseRows(const ConstraintContext& context) {
  return std::make_unique<GoalPoseRows>(context);
}

std::unique_ptr<ConstraintSet> makeGoalRestRows(const ConstraintContext& context) {
  return std::make_unique<GoalRestRows>(context);
}

}  // namespace pemo::tasks::detail
