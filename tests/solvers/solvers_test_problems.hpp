#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pemo/solvers/nlp_problem.hpp"

namespace pemo::solvers::test {

/// An NlpProblem assembled from plain data and lambdas, so each test problem is a table entry.
struct ProblemSpec {
  int n = 0;
  int m = 0;
  Eigen::VectorXd xLower, xUpper, cLower, cUpper, x0;
  std::vector<SparseEntry> jacobian;
  std::function<void(const Eigen::VectorXd&, double&, Eigen::Ref<Eigen::VectorXd>)> values;
  std::function<void(const Eigen::VectorXd&, Eigen::Ref<Eigen::VectorXd>,
                     Eigen::Ref<Eigen::VectorXd>)>
      derivatives;
  std::vector<SparseEntry> hessian;  // lower triangle; empty = no Hessian
  std::function<void(const Eigen::VectorXd&, double, const Eigen::VectorXd&,
                     Eigen::Ref<Eigen::VectorXd>)>
      hessianValues;
};

class SpecProblem : public NlpProblem {
 public:
  explicit SpecProblem(ProblemSpec spec) : spec_(std::move(spec)) {}

  int numVariables() const override { return spec_.n; }
  int numConstraints() const override { return spec_.m; }
  Eigen::VectorXd variableLower() const override { return spec_.xLower; }
  Eigen::VectorXd variableUpper() const override { return spec_.xUpper; }
  Eigen::VectorXd constraintLower() const override { return spec_.cLower; }
  Eigen::VectorXd constraintUpper() const override { return spec_.cUpper; }
  Eigen::VectorXd initialGuess() const override { return spec_.x0; }
  std::vector<SparseEntry> jacobianStructure() const override { return spec_.jacobian; }
  void evalValues(const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) override {
    ++valueCalls;
    spec_.values(x, f, c);
  }
  void evalDerivatives(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> grad,
                       Eigen::Ref<Eigen::VectorXd> jac) override {
    ++derivativeCalls;
    spec_.derivatives(x, grad, jac);
  }
  bool hasHessian() const override { return useHessian && !spec_.hessian.empty(); }
  std::vector<SparseEntry> hessianStructure() const override { return spec_.hessian; }
  void evalHessian(const Eigen::VectorXd& x, double objFactor, const Eigen::VectorXd& lambda,
                   Eigen::Ref<Eigen::VectorXd> values) override {
    spec_.hessianValues(x, objFactor, lambda, values);
  }

  ProblemSpec& spec() { return spec_; }

  bool useHessian = false;
  int valueCalls = 0;
  int derivativeCalls = 0;

 private:
  ProblemSpec spec_;
};

/// A problem of the shared table with its known solution.
struct KnownProblem {
  std::string name;
  ProblemSpec spec;
  double fStar = 0.0;
  Eigen::VectorXd xStar;  // empty when the minimizer is not unique
  bool hasEqualities = false;
};

/// Dense row-major structure of an m x n matrix.
std::vector<SparseEntry> denseStructure(int m, int n);

KnownProblem hs071();
KnownProblem hs035();
KnownProblem rosenbrockDisk();
KnownProblem equalityLeastSquares();
KnownProblem manyInequalities();
KnownProblem annulus();
/// Two incompatible constraints: x0^2 + x1^2 <= 1 and x0 + x1 >= 3.
ProblemSpec infeasible();

/// Every problem with a known optimum.
std::vector<KnownProblem> knownProblems();

/// A spec of n variables in [lower, upper] and m rows, the rest to be filled in.
ProblemSpec boxedSpec(int n, int m, double lower, double upper);

}  // namespace pemo::solvers::test
