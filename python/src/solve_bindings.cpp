// pemo.Problem (a problem file, or a dict with the same keys through the same parser),
// pemo.solve's core (the GIL released while solving), its result and the solution trajectory.

#include <pybind11/stl.h>

#include <cmath>
#include <optional>

#include "bindings.hpp"
#include "pemo/core/error.hpp"
#include "pemo/core/log.hpp"
#include "pemo/multibody/dynamics.hpp"
#include "pemo/tasks/multi_start.hpp"
#include "pemo/tasks/problem_file.hpp"
#include "pemo/tasks/task.hpp"
#include "robot.hpp"
#include "summary_json.hpp"

namespace pemo::python {
namespace {

/// A problem as given: a file, or YAML text (a dict rendered by pemo/__init__.py) with the
/// name it has in messages; plus "key.path=value" overrides. Each solve loads it afresh, so
/// solves in several threads share nothing but the immutable text.
struct Problem {
  std::string path;
  std::optional<std::string> text;
  std::vector<std::string> overrides;
  std::vector<py::object> costHandles;  ///< keep Python costs registered while we live
  ModelPtr model;
  tasks::TaskSpec spec;
  std::string costName;
};

tasks::Task loadTask(const Problem& p, const std::vector<std::string>& extra) {
  std::vector<std::string> overrides = p.overrides;
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  if (!p.text) return tasks::loadTask(p.path, overrides);
  return tasks::loadParsedTask(tasks::parseProblemText(*p.text, p.path, overrides), p.path, {});
}

Problem makeProblem(std::string path, std::optional<std::string> text,
                    std::vector<std::string> overrides, std::vector<py::object> costHandles) {
  Problem p{std::move(path),
            std::move(text),
            std::move(overrides),
            std::move(costHandles),
            nullptr,
            {},
            {}};
  // Everything the file says is checked now, the plugin loaded and created included.
  tasks::Task task = loadTask(p, {});
  p.costName = task.cost->library().name();
  p.model = std::make_shared<const multibody::Model>(std::move(task.model));
  p.spec = std::move(task.spec);
  return p;
}

Array vectorCopy(const Eigen::VectorXd& v) {
  Array out = newArray({v.size()});
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

/// A solution (or initial guess) q(t) on [0, t_f] with the model that turns it into forces.
struct Trajectory {
  ModelPtr model;
  spline::JointTrajectory spline;

  /// The times as a vector, checked: finite and in [0, t_f]; a scalar is one time.
  Eigen::VectorXd times(const Array& t) const {
    if (t.ndim() > 1) throw InputError("t: expected a number or a 1-D array of times [s]");
    const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(t.data(), t.size());
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (!(v(i) >= 0.0 && v(i) <= spline.finalTime()))
        throw InputError("t: entry " + std::to_string(i) + " (" + std::to_string(v(i)) +
                         " s) is not a time in [0, t_f = " + std::to_string(spline.finalTime()) +
                         " s]");
    return v;
  }
  /// Shape of a result with @p trailing axes per time: a scalar t drops the time axis.
  static std::vector<py::ssize_t> shape(const Array& t, std::vector<py::ssize_t> trailing) {
    if (t.ndim() == 1) trailing.insert(trailing.begin(), t.shape(0));
    return trailing;
  }

  Array derivative(const Array& t, int order) const {
    const auto ts = times(t);
    const int n = spline.numJoints();
    Array out(shape(t, {n}));
    for (Eigen::Index i = 0; i < ts.size(); ++i)
      spline.derivative(ts(i), order, Eigen::Map<Eigen::VectorXd>(out.mutable_data() + i * n, n));
    return out;
  }

  py::dict evaluate(const Array& t) const {
    const auto ts = times(t);
    const int n = spline.numJoints();
    Array q(shape(t, {n})), qd(shape(t, {n})), qdd(shape(t, {n})), tau(shape(t, {n})),
        wrench(shape(t, {n, 6}));
    multibody::Data data(*model);
    for (Eigen::Index i = 0; i < ts.size(); ++i) {
      Eigen::Map<Eigen::VectorXd> qi(q.mutable_data() + i * n, n),
          qdi(qd.mutable_data() + i * n, n), qddi(qdd.mutable_data() + i * n, n);
      spline.evaluate(ts(i), qi, qdi, qddi);
      multibody::computeInverseDynamics(*model, data, qi, qdi, qddi);
      std::copy(data.tau.data(), data.tau.data() + n, tau.mutable_data() + i * n);
      for (int j = 0; j < n; ++j)
        for (int r = 0; r < 6; ++r)
          wrench.mutable_data()[(i * n + j) * 6 + r] = data.wrench[static_cast<std::size_t>(j)](r);
    }
    py::dict out;
    out["q"] = q;
    out["qd"] = qd;
    out["qdd"] = qdd;
    out["tau"] = tau;
    out["wrench"] = wrench;
    return out;
  }
};

/// What pemo.solve returns.
struct Result {
  std::string status, message, solver;
  bool success = false, solverSuccess = false, verified = false;
  double objective = 0, finalTime = 0, maxViolation = 0, solveTime = 0, evaluationTime = 0;
  int iterations = 0, evaluations = 0, rounds = 0;
  py::object summary;
  std::optional<Trajectory> trajectory, initialGuess;
};

Result solve(const Problem& p, const std::vector<std::string>& extra) {
  tasks::Task task = loadTask(p, extra);  // with the GIL: a Python cost is created here
  std::optional<tasks::TaskResult> r;
  {
    py::gil_scoped_release release;
    Log quiet(Verbosity::Quiet);
    r.emplace(tasks::solveTaskFromStarts(task, task.spec.solverOptions, quiet));
  }
  const double tolerance = task.spec.verify.tolerance;
  Result out;
  out.status = solvers::toString(r->solve.status);
  out.message = r->solve.message;
  out.solver = task.spec.solver;
  out.success = r->success(tolerance);
  out.solverSuccess = r->solve.success();
  out.verified = r->verification.worst() <= tolerance;
  out.objective = r->cost;
  out.finalTime = r->trajectory.finalTime();
  out.maxViolation = r->verification.worst();
  out.solveTime = r->solveTime;
  out.evaluationTime = r->evaluationTime;
  out.iterations = r->iterations;
  out.evaluations = r->evaluations;
  out.rounds = r->rounds;
  out.summary = py::module_::import("json").attr("loads")(app::summaryJson(task, *r).dump());
  const auto model = std::make_shared<const multibody::Model>(task.model);
  out.trajectory = Trajectory{model, r->trajectory};
  out.initialGuess = Trajectory{model, r->initialGuess};
  return out;
}

py::dict limitsDict(const tasks::LimitSet& l) {
  py::dict out;
  out["lower"] = vectorCopy(l.lower);
  out["upper"] = vectorCopy(l.upper);
  out["velocity"] = vectorCopy(l.velocity);
  out["effort"] = vectorCopy(l.effort);
  return out;
}

}  // namespace

void registerSolve(py::module_& m) {
  py::class_<Problem>(m, "Problem", R"doc(
A point-to-point problem, validated: its URDF loaded, its cost plugin found and created.
Make one with pemo.Problem.from_file(path) or pemo.Problem.from_dict(d) (pemo/__init__.py);
both go through pemo's problem-file parser (docs/problem-file.md), with its checks and
messages.)doc")
      .def(py::init(&makeProblem), py::arg("path"), py::arg("text"), py::arg("overrides"),
           py::arg("cost_handles"))
      .def_property_readonly(
          "name", [](const Problem& p) { return p.spec.name; }, "Problem name.")
      .def_property_readonly(
          "file", [](const Problem& p) { return p.spec.file; },
          "The problem file, or the name a dict has in messages.")
      .def_property_readonly(
          "joint_names", [](const Problem& p) { return p.model->jointNames(); },
          "Joint names in model order.")
      .def_property_readonly(
          "model", [](const Problem& p) { return Robot(*p.model); },
          "The model as loaded for this problem (locked joints, gravity, actuators).")
      .def_property_readonly(
          "start", [](const Problem& p) { return vectorCopy(p.spec.start); }, "q(0) [rad | m].")
      .def_property_readonly(
          "goal", [](const Problem& p) { return vectorCopy(p.spec.goal); }, "q(t_f) [rad | m].")
      .def_property_readonly(
          "limits", [](const Problem& p) { return limitsDict(p.spec.limits); },
          "Limits as used: lower, upper [rad | m], velocity [rad/s | m/s], effort [N m | N].")
      .def_property_readonly(
          "backend", [](const Problem& p) { return p.spec.solver; }, "solver.backend.")
      .def_property_readonly(
          "cost", [](const Problem& p) { return p.costName; },
          "Name of the cost (the plugin's name; \"python\" for a Python cost).")
      .def("__repr__", [](const Problem& p) {
        return "<pemo.Problem " + p.spec.name + " (" + p.spec.file + ")>";
      });

  py::class_<Trajectory>(m, "Trajectory", R"doc(
A joint trajectory q(t), t in [0, t_f] [s], with the model's dynamics along it. Every method
takes t as a number or a 1-D array of times; a result has a leading axis per time (none for
a number). Units: q [rad | m], qd [/s], qdd [/s^2], tau [N m | N], wrench rows
(fx, fy, fz [N], mx, my, mz [N m]).)doc")
      .def_property_readonly(
          "final_time", [](const Trajectory& t) { return t.spline.finalTime(); }, "t_f [s].")
      .def_property_readonly("joint_names",
                             [](const Trajectory& t) { return t.model->jointNames(); })
      .def_property_readonly(
          "knots", [](const Trajectory& t) { return vectorCopy(t.spline.basis().knots()); },
          "Clamped knots on [0, 1]: q(t) = sum_j c_j N_j(t / t_f).")
      .def_property_readonly(
          "coefficients",
          [](const Trajectory& t) {
            const auto& d = t.spline.controlPoints();
            Array out = newArray({d.rows(), d.cols()});
            Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
                out.mutable_data(), d.rows(), d.cols()) = d;
            return out;
          },
          "B-spline coefficients (N, control points) [rad | m].")
      .def(
          "q", [](const Trajectory& t, const Array& ts) { return t.derivative(ts, 0); },
          py::arg("t"), "Positions (.., N).")
      .def(
          "qd", [](const Trajectory& t, const Array& ts) { return t.derivative(ts, 1); },
          py::arg("t"), "Velocities (.., N).")
      .def(
          "qdd", [](const Trajectory& t, const Array& ts) { return t.derivative(ts, 2); },
          py::arg("t"), "Accelerations (.., N).")
      .def(
          "tau",
          [](const Trajectory& t, const Array& ts) { return py::object(t.evaluate(ts)["tau"]); },
          py::arg("t"), "Joint forces (.., N).")
      .def(
          "wrench",
          [](const Trajectory& t, const Array& ts) { return py::object(t.evaluate(ts)["wrench"]); },
          py::arg("t"), "Reaction wrenches (.., N, 6), row j = W of joint j.")
      .def("evaluate", &Trajectory::evaluate, py::arg("t"),
           "All of them at once: {\"q\", \"qd\", \"qdd\", \"tau\", \"wrench\"}.");

  py::class_<Result>(m, "Result", "What pemo.solve returns.")
      .def_readonly("status", &Result::status,
                    "solved, acceptable, iteration_limit, time_limit, infeasible, "
                    "numerical_error, evaluation_error, user_stop or invalid_problem.")
      .def_readonly("success", &Result::success,
                    "pemo's verdict: the backend converged and the dense grid is verified.")
      .def_readonly("solver_success", &Result::solverSuccess,
                    "The backend converged (status solved or acceptable).")
      .def_readonly("verified", &Result::verified,
                    "Every limit holds on the dense grid within verify.tolerance.")
      .def_readonly("message", &Result::message, "Why the solve ended, in pemo's words.")
      .def_readonly("solver", &Result::solver, "Backend name.")
      .def_readonly("objective", &Result::objective, "Cost J at the solution (its units).")
      .def_readonly("final_time", &Result::finalTime, "t_f [s].")
      .def_readonly(
          "max_violation", &Result::maxViolation,
          "Worst normalized violation on the dense grid and between its points (0 = none).")
      .def_readonly("iterations", &Result::iterations, "Backend iterations, all rounds.")
      .def_readonly("evaluations", &Result::evaluations, "Problem evaluations, all rounds.")
      .def_readonly("rounds", &Result::rounds, "Solves run (1 + refinement rounds).")
      .def_readonly("solve_time", &Result::solveTime, "Wall time of all rounds [s].")
      .def_readonly("evaluation_time", &Result::evaluationTime,
                    "Of which inside pemo's evaluations (dynamics, cost) [s].")
      .def_readonly("summary", &Result::summary,
                    "summary.json of `pemo solve` as a dict (docs/cli.md).")
      .def_readonly("trajectory", &Result::trajectory, "The solution (a pemo.Trajectory).")
      .def_readonly("initial_guess", &Result::initialGuess, "The initial guess.")
      .def("__repr__", [](const Result& r) {
        return "<pemo.Result " + r.status + ", objective " + std::to_string(r.objective) +
               ", t_f " + std::to_string(r.finalTime) + " s>";
      });

  m.def("_solve", &solve, py::arg("problem"), py::arg("overrides"));
}

}  // namespace pemo::python
