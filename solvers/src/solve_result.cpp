#include "pemo/solvers/solve_result.hpp"

namespace pemo::solvers {

const char* toString(SolveStatus status) {
  switch (status) {
    case SolveStatus::Solved:
      return "solved";
    case SolveStatus::Acceptable:
      return "acceptable";
    case SolveStatus::NotOptimal:
      return "not_optimal";
    case SolveStatus::IterationLimit:
      return "iteration_limit";
    case SolveStatus::TimeLimit:
      return "time_limit";
    case SolveStatus::Infeasible:
      return "infeasible";
    case SolveStatus::NumericalError:
      return "numerical_error";
    case SolveStatus::EvaluationError:
      return "evaluation_error";
    case SolveStatus::UserStop:
      return "user_stop";
    case SolveStatus::Interrupted:
      return "interrupted";
    case SolveStatus::InvalidProblem:
      return "invalid_problem";
  }
  return "unknown";
}

}  // namespace pemo::solvers
