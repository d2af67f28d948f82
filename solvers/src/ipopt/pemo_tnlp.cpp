#include "pemo_tnlp.hpp"

#include <algorithm>

namespace pemo::solvers::detail {

using Ipopt::Index;
using Ipopt::Number;

namespace {

void orStop(bool ok) {
  if (!ok) throw StopIpopt{};
}

}  // namespace

bool PemoTnlp::get_nlp_info(Index& n, Index& m, Index& nnzJac, Index& nnzHess,
                            IndexStyleEnum& style) {
  n = evaluator_.numVariables();
  m = evaluator_.numConstraints();
  nnzJac = evaluator_.jacobianNonzeros();
  nnzHess = evaluator_.hessianNonzeros();
  style = C_STYLE;
  return true;
}

bool PemoTnlp::get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) {
  // Ipopt reads +-inf as "no bound" because they lie beyond its +-1e19 thresholds.
  std::copy_n(evaluator_.variableLower().data(), n, xl);
  std::copy_n(evaluator_.variableUpper().data(), n, xu);
  std::copy_n(evaluator_.constraintLower().data(), m, gl);
  std::copy_n(evaluator_.constraintUpper().data(), m, gu);
  return true;
}

bool PemoTnlp::get_starting_point(Index n, bool, Number* x, bool initZ, Number* zL, Number* zU,
                                  Index m, bool initLambda, Number* lambda) {
  std::copy_n(evaluator_.initialGuess().data(), n, x);
  // Ipopt asks for multipliers only with warm_start_init_point, which a user may also set
  // without a dual start: then they start at 0 and Ipopt pushes them into the interior.
  const bool given = !dual_.empty();
  if (initZ) {
    // z = zU - zL, both >= 0 in Ipopt.
    for (Index i = 0; i < n; ++i) {
      const double z = given ? dual_.boundMultipliers[i] : 0.0;
      zL[i] = std::max(-z, 0.0);
      zU[i] = std::max(z, 0.0);
    }
  }
  if (initLambda) {
    for (Index j = 0; j < m; ++j) lambda[j] = given ? dual_.constraintMultipliers[j] : 0.0;
  }
  return true;
}

bool PemoTnlp::eval_f(Index, const Number* x, bool, Number& f) {
  orStop(evaluator_.objective(x, f));
  return true;
}

bool PemoTnlp::eval_grad_f(Index, const Number* x, bool, Number* grad) {
  orStop(evaluator_.gradient(x, grad));
  return true;
}

bool PemoTnlp::eval_g(Index, const Number* x, bool, Index, Number* g) {
  orStop(evaluator_.constraints(x, g));
  return true;
}

bool PemoTnlp::eval_jac_g(Index, const Number* x, bool, Index, Index, Index* rows, Index* cols,
                          Number* values) {
  if (values == nullptr) {
    const auto& structure = evaluator_.jacobianStructure();
    for (std::size_t k = 0; k < structure.size(); ++k) {
      rows[k] = structure[k].row;
      cols[k] = structure[k].col;
    }
    return true;
  }
  orStop(evaluator_.jacobianValues(x, values));
  return true;
}

bool PemoTnlp::eval_h(Index, const Number* x, bool, Number objFactor, Index, const Number* lambda,
                      bool, Index, Index* rows, Index* cols, Number* values) {
  if (!evaluator_.hasHessian()) return false;
  if (values == nullptr) {
    const auto& structure = evaluator_.hessianStructure();
    for (std::size_t k = 0; k < structure.size(); ++k) {
      rows[k] = structure[k].row;
      cols[k] = structure[k].col;
    }
    return true;
  }
  orStop(evaluator_.hessianValues(x, objFactor, lambda, values));
  return true;
}

void PemoTnlp::finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* zL,
                                 const Number* zU, Index m, const Number* g, const Number* lambda,
                                 Number, const Ipopt::IpoptData*,
                                 Ipopt::IpoptCalculatedQuantities*) {
  x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  finalViolation_ = evaluator_.maxViolation(x_, Eigen::Map<const Eigen::VectorXd>(g, m));
  // Ipopt's Lagrangian is f + gᵀλ - zLᵀ(x - xL) - zUᵀ(xU - x), which is pemo's convention for λ
  // and z = zU - zL.
  lambda_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
  z_ = Eigen::Map<const Eigen::VectorXd>(zU, n) - Eigen::Map<const Eigen::VectorXd>(zL, n);
}

bool PemoTnlp::intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number,
                                     Number, Number, Number, Number, Number, Index,
                                     const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  iterations_ = iter;
  return evaluator_.iterationDone(iter);
}

}  // namespace pemo::solvers::detail
