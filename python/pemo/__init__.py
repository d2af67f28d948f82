"""pemo: optimal point-to-point motions of robot arms, from Python.

Models and dynamics (pemo.Model), problems from YAML files or dicts (pemo.Problem), solves
(pemo.solve) with their results and trajectories, costs written in Python, the cost plugins
and solver backends found. SI units throughout. docs/python.md is the guide.
"""

import json
import math
import os

from . import _pemo
from ._pemo import (  # noqa: F401  (re-exported)
    CostSample,
    Error,
    InputError,
    Model,
    ModelError,
    PluginError,
    Result,
    SolverError,
    Trajectory,
    backends,
    plugins,
)

__version__ = _pemo.__version__

# Tracebacks and reprs say pemo.InputError, not pemo._pemo.InputError.
for _cls in (CostSample, Error, InputError, Model, ModelError, PluginError, Result, SolverError,
             Trajectory):
    _cls.__module__ = __name__

#: Options every backend takes in solve(options=...) (problem-file key solver.options).
COMMON_OPTIONS = ("tolerance", "constraint_tolerance", "max_iterations", "max_wall_time",
                  "print_level")

#: The name a problem given as a dict has in error messages.
DICT_PROBLEM_NAME = "<dict>"


def _yaml_value(value):
    """A Python value as YAML text (JSON is YAML): numpy arrays become lists, inf/nan the
    YAML spellings the problem parser reports as such."""
    def plain(v):
        if hasattr(v, "tolist"):
            return plain(v.tolist())
        if isinstance(v, dict):
            return {str(k): plain(x) for k, x in v.items()}
        if isinstance(v, (list, tuple)):
            return [plain(x) for x in v]
        if isinstance(v, float) and not math.isfinite(v):
            return ".nan" if math.isnan(v) else (".inf" if v > 0 else "-.inf")
        return v
    try:
        return json.dumps(plain(value), ensure_ascii=False, allow_nan=False)
    except (TypeError, ValueError) as e:
        raise InputError(f"cannot write {value!r} as a problem value: {e}") from None


def _is_python_cost(value):
    return not isinstance(value, str) and callable(getattr(value, "running", None))


def _overrides(overrides):
    """{key.path: value} or ["key.path=value", ...] as override strings."""
    if overrides is None:
        return []
    if isinstance(overrides, dict):
        return [f"{k}={_yaml_value(v)}" for k, v in overrides.items()]
    return [str(o) for o in overrides]


class Problem(_pemo.Problem):
    """A point-to-point problem, validated (URDF loaded, cost created); see docs/python.md."""

    @classmethod
    def from_file(cls, path, overrides=None):
        """The problem file at `path` (docs/problem-file.md); overrides as `pemo solve --set`:
        {"trajectory.samples": 200} or ["trajectory.samples=200"].
        Raises pemo.InputError / ModelError / PluginError with the file's line and key."""
        return cls(os.fspath(path), None, _overrides(overrides), [])

    @classmethod
    def from_dict(cls, problem, base_dir=None, overrides=None):
        """A problem given as a dict with the keys of a problem file, checked by the same parser
        with the same messages (they name it '<dict>'). Relative paths (model.urdf, a plugin
        file) are relative to `base_dir` (default: the working folder). cost.plugin may be a
        Python cost object instead of a plugin name (see docs/python.md)."""
        if not isinstance(problem, dict):
            raise InputError(f"{DICT_PROBLEM_NAME}: a problem is a dict with keys model, "
                             f"trajectory, start, goal, cost; got {type(problem).__name__}")
        problem = dict(problem)
        handles = []
        cost = problem.get("cost")
        if isinstance(cost, dict) and _is_python_cost(cost.get("plugin")):
            if "parameters" in cost:
                raise InputError(f"{DICT_PROBLEM_NAME}: cost.parameters: a Python cost takes "
                                 "its parameters as an object, not from the problem")
            handles.append(_pemo._CostHandle(cost["plugin"]))
            problem["cost"] = {"plugin": "python"}
        text = _yaml_value(problem)
        name = os.path.join(os.path.abspath(base_dir or os.getcwd()), DICT_PROBLEM_NAME)
        extra = [o for h in handles for o in h.overrides]
        return cls(name, text, extra + _overrides(overrides), handles)


def solve(problem, backend=None, options=None, cost=None, starts=None):
    """Solves `problem` (a pemo.Problem, a dict or a problem file path) and verifies the
    result on the dense grid; returns a pemo.Result. The GIL is released while it runs, so
    solves in several threads run in parallel (Ipopt serializes itself).

    backend: "slsqp", "ipopt", ... (pemo.backends()), default the problem's solver.backend;
    options: {name: value} added to the problem's solver.options, common ones
    (pemo.COMMON_OPTIONS) and backend ones ("ipopt.mu_strategy", "nlopt.<name>"), checked as in
    a problem file; cost: a Python cost object replacing the problem's cost for this solve;
    starts: solve from this many starts (the guess and starts - 1 perturbed ones, in parallel;
    solver.starts of the problem file) and keep the best certified optimum, every start listed
    in result.summary["starts"].
    Invalid input raises pemo.InputError (or ModelError, PluginError); a solve that fails is
    a result whose status says why, not an exception."""
    if isinstance(problem, dict):
        problem = Problem.from_dict(problem)
    elif not isinstance(problem, _pemo.Problem):
        problem = Problem.from_file(problem)
    extra = []
    if backend is not None:
        extra.append(f"solver.backend={_yaml_value(str(backend))}")
    if options is not None:
        if not isinstance(options, dict):
            raise InputError("options: expected a dict {name: value}")
        extra += [f"solver.options.{k}={_yaml_value(v)}" for k, v in options.items()]
    if starts is not None:
        extra.append(f"solver.starts={_yaml_value(starts)}")
    handle = None
    if cost is not None:
        handle = _pemo._CostHandle(cost)
        extra += handle.overrides
    try:
        return _pemo._solve(problem, extra)
    finally:
        del handle
