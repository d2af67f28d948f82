#include "nlp/partitioned_sr1.hpp"

namespace pemo::tasks::detail {

PartitionedSr1::PartitionedSr1(const SplineVariables& variables, const SampleState& state,
                               const CostTerm& cost, const std::vector<PlacedSet>& sets,
                               PointToPointProblem::HessianUpdates& updates)
    : state_(state), cost_(cost), sets_(sets), updates_(updates), elements_(variables, sets) {
  const int E = elements_.size();
  const int S = variables.numSamples();
  matrices_.assign(static_cast<std::size_t>(S), solvers::Sr1Matrix(E));
  coords_.resize(E, S);
  prevCoords_.resize(E, S);
  costBasis_.resize(E, S);
  prevCostBasis_.resize(E, S);
  for (const auto& placed : sets) {
    rowBasis_.push_back(Eigen::MatrixXd::Zero(E, placed.set->numRows()));
    setLambda_.emplace_back(placed.set->numRows());
  }
  prevRowBasis_ = rowBasis_;
  gNew_.resize(E, S);
  gOld_.resize(E, S);
  prevX_.resize(variables.size());
}

void PartitionedSr1::gather() {
  elements_.coordinates(state_, coords_);
  costBasis_ = cost_.elementGradients();
  for (std::size_t s = 0; s < sets_.size(); ++s)
    sets_[s].set->elementGradients(state_, rowBasis_[s]);
}

void PartitionedSr1::update(const Eigen::VectorXd& x, double objFactor,
                            const Eigen::VectorXd& lambda) {
  if (started_ && x != prevX_) {
    // Both gradients at the multipliers of this call, so y is the change of one function.
    gNew_.noalias() = objFactor * costBasis_;
    gOld_.noalias() = objFactor * prevCostBasis_;
    for (std::size_t s = 0; s < sets_.size(); ++s) {
      const auto& placed = sets_[s];
      for (int row = 0; row < placed.set->numRows(); ++row) {
        const int k = placed.set->elementSample(row);
        if (k < 0) continue;
        const double l = lambda[placed.rows[static_cast<std::size_t>(row)]];
        gNew_.col(k) += l * rowBasis_[s].col(row);
        gOld_.col(k) += l * prevRowBasis_[s].col(row);
      }
    }
    gNew_ -= gOld_;
    prevCoords_ = coords_ - prevCoords_;
    for (std::size_t k = 0; k < matrices_.size(); ++k) {
      const auto column = static_cast<Eigen::Index>(k);
      if (matrices_[k].update(prevCoords_.col(column), gNew_.col(column)))
        ++updates_.applied;
      else
        ++updates_.skipped;
    }
  }
  prevX_ = x;
  prevCoords_.swap(coords_);
  prevCostBasis_.swap(costBasis_);
  prevRowBasis_.swap(rowBasis_);
  started_ = true;
}

void PartitionedSr1::evaluate(const Eigen::VectorXd& x, double objFactor,
                              const Eigen::VectorXd& lambda, Eigen::Ref<Eigen::VectorXd> values) {
  gather();
  update(x, objFactor, lambda);
  values.setZero();
  for (std::size_t k = 0; k < matrices_.size(); ++k)
    if (matrices_[k].started()) elements_.add(static_cast<int>(k), matrices_[k].matrix(), values);
  for (std::size_t s = 0; s < sets_.size(); ++s) {
    const auto& placed = sets_[s];
    auto& local = setLambda_[s];
    for (int row = 0; row < placed.set->numRows(); ++row)
      local[row] = lambda[placed.rows[static_cast<std::size_t>(row)]];
    placed.set->addSecondDerivatives(state_, local, {values, elements_.setPositions(s)});
  }
}

}  // namespace pemo::tasks::detail
