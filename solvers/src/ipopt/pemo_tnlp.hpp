#pragma once

#include <IpTNLP.hpp>

#include "pemo/solvers/evaluator.hpp"

namespace pemo::solvers::detail {

/// Thrown from TNLP callbacks when the Evaluator asks to stop: Ipopt catches it at once and
/// returns NonIpopt_Exception_Thrown, whereas a `false` from an eval_* makes Ipopt cut the step
/// and retry. The real reason stays in the Evaluator.
struct StopIpopt {};

/// Ipopt's view of a pemo problem: every callback goes through the Evaluator.
class PemoTnlp final : public Ipopt::TNLP {
 public:
  /// `dual` (empty, or checked sizes m and n) starts the multipliers when Ipopt asks for them
  /// (warm_start_init_point); it must outlive the solve.
  PemoTnlp(Evaluator& evaluator, const DualStart& dual)
      : evaluator_(evaluator), dual_(dual), x_(evaluator.initialGuess()) {}

  /// The final point (x0 when Ipopt never reached finalize_solution).
  const Eigen::VectorXd& x() const { return x_; }
  /// Final multipliers in SolveResult's convention (empty when Ipopt never reached
  /// finalize_solution).
  const Eigen::VectorXd& constraintMultipliers() const { return lambda_; }
  const Eigen::VectorXd& boundMultipliers() const { return z_; }
  /// Absolute max violation Ipopt's final point had according to pemo's bounds.
  double finalViolation() const { return finalViolation_; }
  /// Iterations Ipopt reported through intermediate_callback (restoration included).
  int iterations() const { return iterations_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnzJac, Ipopt::Index& nnzHess,
                    IndexStyleEnum& style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m,
                       Ipopt::Number* gl, Ipopt::Number* gu) override;
  bool get_starting_point(Ipopt::Index n, bool initX, Ipopt::Number* x, bool initZ,
                          Ipopt::Number* zL, Ipopt::Number* zU, Ipopt::Index m, bool initLambda,
                          Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool newX, Ipopt::Number& f) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool newX, Ipopt::Number* grad) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool newX, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool newX, Ipopt::Index m,
                  Ipopt::Index nnz, Ipopt::Index* rows, Ipopt::Index* cols,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool newX, Ipopt::Number objFactor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool newLambda, Ipopt::Index nnz,
              Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* zL, const Ipopt::Number* zU, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda, Ipopt::Number f,
                         const Ipopt::IpoptData* data,
                         Ipopt::IpoptCalculatedQuantities* cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number f,
                             Ipopt::Number infPr, Ipopt::Number infDu, Ipopt::Number mu,
                             Ipopt::Number dNorm, Ipopt::Number regularization,
                             Ipopt::Number alphaDu, Ipopt::Number alphaPr, Ipopt::Index lsTrials,
                             const Ipopt::IpoptData* data,
                             Ipopt::IpoptCalculatedQuantities* cq) override;

 private:
  Evaluator& evaluator_;
  const DualStart& dual_;
  Eigen::VectorXd x_, lambda_, z_;
  double finalViolation_ = 0.0;
  int iterations_ = 0;
};

}  // namespace pemo::solvers::detail
