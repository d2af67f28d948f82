#pragma once

/// @file stopped_solve.hpp
/// The result of a solve ended from outside before its backend returned (a watchdog at the
/// wall-time limit): rebuilt from the last iterate the backend reported, without the problem's
/// constraint rows or derivatives, which can be what made the backend step too long.

#include <string>

#include <Eigen/Core>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/solvers/solve_result.hpp"
#include "pemo/tasks/task.hpp"

namespace pemo::tasks {

/// Verification of `trajectory` on the dense grid of task.spec (verify.density · (samples - 1)
/// + 1 points, and the workspace bounds), as solveTask() verifies every round; with
/// `searchBetween`, every maximum near a limit is also searched between its grid points.
Verification verifyTrajectory(const Task& task, const spline::JointTrajectory& trajectory,
                              bool searchBetween = true);

/// What a solve of `task` ended from outside returns: `status` with `message`, the trajectory of
/// variables `x` (the last iterate the backend reported; empty: none, the initial guess), J there
/// evaluated again (NaN when the cost fails), the NLP objective with the problem's scale, its
/// verification on the dense grid only (the search between grid points costs more inverse
/// dynamics than the grid itself, and the time is up), no optimality certificate, `iterations` and
/// `elapsed` [s] as the caller counted them.
/// @throws pemo::InputError when x is neither empty nor of the problem's size.
TaskResult stoppedTaskResult(Task& task, const Eigen::VectorXd& x, solvers::SolveStatus status,
                             std::string message, int iterations, double elapsed);

}  // namespace pemo::tasks
