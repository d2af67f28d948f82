// PointToPointProblem as a composition of its pieces (nlp/): it merges the constraint sets'
// rows into one order, runs the dynamics pass that feeds every piece, and lets each set write
// its values at its rows' places in the backend's arrays.

#include "pemo/tasks/point_to_point.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "nlp/constraint_sets.hpp"
#include "nlp/cost_term.hpp"
#include "nlp/exact_hessian.hpp"
#include "nlp/partitioned_sr1.hpp"
#include "nlp/sample_state.hpp"
#include "nlp/spline_variables.hpp"
#include "pemo/core/error.hpp"
#include "problem_helpers.hpp"

namespace pemo::tasks {

using detail::kSameTime;

PointToPointProblem::PointToPointProblem(const multibody::Model& model, const TaskSpec& spec,
                                         CostInstance& cost,
                                         const std::vector<RefinementRow>& refinement)
    : spec_(spec) {
  const int J = model.nq();
  if (spec.start.size() != J || spec.goal.size() != J || cost.nq() != J)
    throw InputError(spec.file + ": start, goal and cost must have one entry per joint (" +
                     std::to_string(J) + ")");
  variables_ = std::make_unique<detail::SplineVariables>(spec, refinement);
  dynamics_ =
      std::make_unique<detail::SampleDynamics>(model, *variables_, cost.wrenchJointIndices());
  state_ = std::make_unique<detail::SampleState>(dynamics_->makeState());
  cost_ = std::make_unique<detail::CostTerm>(model, *variables_, spec, cost);
  for (auto& set : detail::makeConstraintSets({*variables_, spec, refinement, model}))
    sets_.push_back({std::move(set), {}, {}});
  placeRows();
  // The elements learn from exact gradients; a finite-difference run (kept to show what exact
  // derivatives buy) must not get them through the back door.
  if (spec.hessian == HessianApproximation::PartitionedSr1 && !spec.finiteDifferences)
    hessian_ = std::make_unique<detail::PartitionedSr1>(*variables_, *state_, *cost_, sets_,
                                                        hessianUpdates_);
  if (spec.hessian == HessianApproximation::Exact && !spec.finiteDifferences)
    hessian_ = std::make_unique<detail::ExactHessian>(model, *variables_, *dynamics_, *state_,
                                                      *cost_, sets_);
  if (hessian_) {
    hessianGrad_.resize(numVariables());
    hessianJac_.resize(static_cast<Eigen::Index>(structure_.size()));
  }
  derivativeX_.resize(numVariables());
  x0_ = initialVariables();
  double f0 = 0.0;
  Eigen::VectorXd c0(numConstraints());
  try {
    computeValues(x0_, f0, c0);
  } catch (const Error&) {
    // A cost that fails at the guess fails again at the solve's first evaluation, which ends
    // the solve with status evaluation_error and the guess as its result; until then the
    // objective is left unscaled.
    f0 = 1.0;
  }
  cost_->setScale(1.0 / std::max(1.0, std::abs(f0)));
}

PointToPointProblem::~PointToPointProblem() = default;

void PointToPointProblem::placeRows() {
  struct Placed {
    int place;
    std::size_t set;
    int row;
  };
  std::vector<Placed> order;
  for (std::size_t s = 0; s < sets_.size(); ++s)
    for (int row = 0; row < sets_[s].set->numRows(); ++row)
      order.push_back({sets_[s].set->place(row), s, row});
  std::stable_sort(order.begin(), order.end(), [](const Placed& a, const Placed& b) {
    return a.place != b.place ? a.place < b.place : a.set < b.set;
  });
  cLower_.resize(static_cast<Eigen::Index>(order.size()));
  cUpper_.resize(cLower_.size());
  for (auto& placed : sets_) {
    placed.rows.assign(static_cast<std::size_t>(placed.set->numRows()), -1);
    placed.entries.assign(placed.set->structure().size(), -1);
  }
  // Each set lists a row's entries together, in local row order: find where each row's start.
  std::vector<std::vector<int>> firstEntry(sets_.size());
  for (std::size_t s = 0; s < sets_.size(); ++s) {
    const auto& entries = sets_[s].set->structure();
    auto& first = firstEntry[s];
    first.assign(static_cast<std::size_t>(sets_[s].set->numRows()) + 1, 0);
    for (const auto& e : entries) ++first[static_cast<std::size_t>(e.row) + 1];
    for (std::size_t r = 1; r < first.size(); ++r) first[r] += first[r - 1];
  }
  structure_.clear();
  for (std::size_t global = 0; global < order.size(); ++global) {
    const Placed& p = order[global];
    auto& placed = sets_[p.set];
    const auto g = static_cast<Eigen::Index>(global);
    placed.rows[static_cast<std::size_t>(p.row)] = static_cast<int>(g);
    cLower_[g] = placed.set->lower(p.row);
    cUpper_[g] = placed.set->upper(p.row);
    const auto& first = firstEntry[p.set];
    for (int e = first[static_cast<std::size_t>(p.row)];
         e < first[static_cast<std::size_t>(p.row) + 1]; ++e) {
      placed.entries[static_cast<std::size_t>(e)] = static_cast<int>(structure_.size());
      structure_.push_back(
          {static_cast<int>(g), placed.set->structure()[static_cast<std::size_t>(e)].col});
    }
  }
}

int PointToPointProblem::numVariables() const {
  return variables_->size();
}
Eigen::VectorXd PointToPointProblem::variableLower() const {
  return variables_->lower();
}
Eigen::VectorXd PointToPointProblem::variableUpper() const {
  return variables_->upper();
}
const Eigen::VectorXd& PointToPointProblem::sampleTaus() const {
  return variables_->samples().taus;
}
double PointToPointProblem::objectiveScale() const {
  return cost_->scale();
}
bool PointToPointProblem::hasHessian() const {
  return hessian_ != nullptr;
}
std::vector<solvers::SparseEntry> PointToPointProblem::hessianStructure() const {
  return hessian_ ? hessian_->structure() : std::vector<solvers::SparseEntry>{};
}

bool PointToPointProblem::samplesLimit(LimitKind kind, int joint) const {
  return std::any_of(sets_.begin(), sets_.end(),
                     [&](const auto& placed) { return placed.set->samplesLimit(kind, joint); });
}

bool PointToPointProblem::constrains(double tau, LimitKind kind, int joint) const {
  return std::any_of(sets_.begin(), sets_.end(),
                     [&](const auto& placed) { return placed.set->constrains(tau, kind, joint); });
}

Eigen::VectorXd PointToPointProblem::multipliersFrom(const PointToPointProblem& previous,
                                                     const Eigen::VectorXd& lambda) const {
  if (lambda.size() != previous.numConstraints())
    throw InputError("point-to-point problem: " + std::to_string(lambda.size()) +
                     " multipliers for " + std::to_string(previous.numConstraints()) + " rows");
  // A row is (set, joint, where); both problems have the same sets, in the same order.
  struct Key {
    std::size_t set;
    detail::ConstraintSet::Key row;
  };
  const auto before = [](const Key& a, const Key& b) {
    if (a.set != b.set) return a.set < b.set;
    if (a.row.joint != b.row.joint) return a.row.joint < b.row.joint;
    return a.row.where < b.row.where - kSameTime;
  };
  std::vector<std::pair<Key, int>> old;
  old.reserve(static_cast<std::size_t>(previous.numConstraints()));
  for (std::size_t s = 0; s < previous.sets_.size(); ++s) {
    const auto& placed = previous.sets_[s];
    for (int r = 0; r < placed.set->numRows(); ++r)
      old.push_back({{s, placed.set->key(r)}, placed.rows[static_cast<std::size_t>(r)]});
  }
  std::sort(old.begin(), old.end(),
            [&](const auto& a, const auto& b) { return before(a.first, b.first); });
  Eigen::VectorXd carried = Eigen::VectorXd::Zero(numConstraints());
  for (std::size_t s = 0; s < sets_.size(); ++s) {
    const auto& placed = sets_[s];
    for (int r = 0; r < placed.set->numRows(); ++r) {
      const Key key{s, placed.set->key(r)};
      const auto it =
          std::lower_bound(old.begin(), old.end(), key,
                           [&](const auto& a, const Key& k) { return before(a.first, k); });
      if (it != old.end() && !before(key, it->first))
        carried[placed.rows[static_cast<std::size_t>(r)]] = lambda[it->second];
    }
  }
  return carried;
}

void PointToPointProblem::evalValues(const Eigen::VectorXd& x, double& f,
                                     Eigen::Ref<Eigen::VectorXd> c) {
  detail::ScopedTimer timer(evaluationTime_);
  computeValues(x, f, c);
}

void PointToPointProblem::computeValues(const Eigen::VectorXd& x, double& f,
                                        Eigen::Ref<Eigen::VectorXd> c) {
  derivativesCurrent_ = false;  // the per-sample state below is overwritten
  dynamics_->begin(x, *state_);
  cost_->begin(false);
  for (int k = 0; k < variables_->numSamples(); ++k)
    cost_->add(k, *state_, dynamics_->evaluate(k, false, *state_));
  f = cost_->end();
  for (const auto& placed : sets_) placed.set->values(*state_, {c, placed.rows});
}

void PointToPointProblem::evalDerivatives(const Eigen::VectorXd& x,
                                          Eigen::Ref<Eigen::VectorXd> grad,
                                          Eigen::Ref<Eigen::VectorXd> jacValues) {
  detail::ScopedTimer timer(evaluationTime_);
  if (spec_.finiteDifferences)
    finiteDifferenceDerivatives(x, grad, jacValues);
  else
    exactDerivatives(x, grad, jacValues);
}

void PointToPointProblem::exactDerivatives(const Eigen::VectorXd& x,
                                           Eigen::Ref<Eigen::VectorXd> grad,
                                           Eigen::Ref<Eigen::VectorXd> jacValues) {
  dynamics_->begin(x, *state_);
  cost_->begin(true);
  for (int k = 0; k < variables_->numSamples(); ++k)
    cost_->add(k, *state_, dynamics_->evaluate(k, true, *state_));
  cost_->end();
  grad = cost_->gradient();
  for (const auto& placed : sets_) placed.set->jacobian(*state_, {jacValues, placed.entries});
  derivativeX_ = x;
  derivativesCurrent_ = true;
}

void PointToPointProblem::finiteDifferenceDerivatives(const Eigen::VectorXd& x,
                                                      Eigen::Ref<Eigen::VectorXd> grad,
                                                      Eigen::Ref<Eigen::VectorXd> jacValues) {
  const int n = numVariables();
  const int m = numConstraints();
  fdPlus_.resize(m);
  fdMinus_.resize(m);
  Eigen::VectorXd xp = x;
  std::vector<std::vector<int>> byColumn(static_cast<std::size_t>(n));
  for (std::size_t e = 0; e < structure_.size(); ++e)
    byColumn[static_cast<std::size_t>(structure_[e].col)].push_back(static_cast<int>(e));
  for (int v = 0; v < n; ++v) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[v]));
    double fp = 0.0;
    double fm = 0.0;
    xp[v] = x[v] + h;
    computeValues(xp, fp, fdPlus_);
    xp[v] = x[v] - h;
    computeValues(xp, fm, fdMinus_);
    xp[v] = x[v];
    grad[v] = (fp - fm) / (2 * h);
    for (const int e : byColumn[static_cast<std::size_t>(v)])
      jacValues[e] = (fdPlus_[structure_[e].row] - fdMinus_[structure_[e].row]) / (2 * h);
  }
}

void PointToPointProblem::evalHessian(const Eigen::VectorXd& x, double objFactor,
                                      const Eigen::VectorXd& lambda,
                                      Eigen::Ref<Eigen::VectorXd> values) {
  if (!hessian_) throw InputError("point-to-point problem: no Hessian (limited memory)");
  if (lambda.size() != numConstraints())
    throw InputError("point-to-point problem: lambda has the wrong size");
  detail::ScopedTimer timer(evaluationTime_);
  // Ipopt asks for the Jacobian at the same point just before: its pass is still in place.
  if (!(derivativesCurrent_ && x == derivativeX_)) exactDerivatives(x, hessianGrad_, hessianJac_);
  hessian_->evaluate(x, objFactor, lambda, values);
}

void PointToPointProblem::setInitialGuess(const Eigen::VectorXd& x0) {
  if (x0.size() != numVariables())
    throw InputError("initial guess has " + std::to_string(x0.size()) + " entries, expected " +
                     std::to_string(numVariables()));
  x0_ = x0;
}

Eigen::VectorXd PointToPointProblem::initialVariables() const {
  return variables_->initial();
}

spline::JointTrajectory PointToPointProblem::trajectory(const Eigen::VectorXd& x) const {
  return variables_->trajectory(x);
}

Eigen::VectorXd PointToPointProblem::variables(const spline::JointTrajectory& trajectory) const {
  return variables_->of(trajectory);
}

Eigen::VectorXd PointToPointProblem::viaTimes(const Eigen::VectorXd& x) const {
  if (x.size() != numVariables())
    throw InputError("point-to-point problem: x has " + std::to_string(x.size()) +
                     " entries, expected " + std::to_string(numVariables()));
  Eigen::VectorXd times(static_cast<Eigen::Index>(spec_.viaPoints.size()));
  variables_->viaTimes(x, times);
  return times;
}

}  // namespace pemo::tasks
